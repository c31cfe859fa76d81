#pragma once
/// Whether a method's networks can read an environment's observations. Every method checks this
/// when it is built, and the config loader checks it too, so that a mismatch is refused before a
/// run generates demonstrations or writes any result.

#include <string>

#include "envs/env_spec.h"
#include "ilpo/nets/net_kind.h"

namespace ilpo::methods {

/// Throws ilpo::InputError unless `kind`'s networks read `spec`'s observations (mlp: vectors,
/// conv: images) and `normalize` is asked only of vectors. `section` is the method's config
/// section ("ilpo", "bc", "bco"), so the message names the key to change.
void check_observation_fit(const std::string& section, nets::NetKind kind, bool normalize,
                           const envs::EnvSpec& spec);

}  // namespace ilpo::methods
