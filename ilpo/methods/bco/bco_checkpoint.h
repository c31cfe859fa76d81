#pragma once
/// BCO's saved networks, `bco.pt`: format tag "ilpo.bco", the networks' options (so that the file
/// alone rebuilds them), the policy under "policy" and the inverse model under
/// "inverse_dynamics".

#include <memory>
#include <string>

#include <c10/core/Device.h>

#include "ilpo/methods/bco/bco_networks.h"
#include "ilpo/methods/saved_policy.h"

namespace ilpo::methods {

constexpr const char* kBcoCheckpointFormat = "ilpo.bco";

/// Throws ilpo::InputError when the file cannot be written.
void save_bco_checkpoint(const std::string& path, const BcoPolicy& policy,
                         const InverseDynamics& inverse);
/// The policy, on `device`, in eval mode. Throws ilpo::InputError naming the file when it is
/// missing, damaged or not BCO's.
BcoPolicy load_bco_checkpoint_policy(const std::string& path, const c10::Device& device);
/// The policy as load_policy returns it (MethodRegistration::load_policy).
std::unique_ptr<SavedPolicy> load_bco_policy(const std::string& path, const std::string& device);

}  // namespace ilpo::methods
