#pragma once
/// The option fields that BC's policy and BCO's networks share (an encoder E_p and an action
/// head: kind, observation_shape, num_actions, encoder_hidden, embedding, leak), written into and
/// read from their checkpoints' options archives (checkpoint_format.h) under the same keys.

#include <string>

#include <torch/torch.h>

#include "ilpo/checkpoint/checkpoint_format.h"
#include "ilpo/nets/net_kind.h"

namespace ilpo::methods {

template <class Options>
void write_encoder_head_fields(torch::serialize::OutputArchive& a, const Options& o) {
  a.write("kind", std::string(nets::to_string(o.kind)));
  a.write("observation_shape", c10::IValue(o.observation_shape));
  a.write("num_actions", o.num_actions);
  a.write("encoder_hidden", o.encoder_hidden);
  a.write("embedding", o.embedding);
  a.write("leak", o.leak);
}

/// Throws ilpo::InputError naming the file and `what` for a missing key or impossible sizes.
template <class Options>
void read_encoder_head_fields(checkpoint::Reader& r, const std::string& what, Options& o) {
  o.kind = nets::parse_net_kind(r.string("kind"));
  o.observation_shape = r.ints("observation_shape");
  o.num_actions = r.integer("num_actions");
  o.encoder_hidden = r.integer("encoder_hidden");
  o.embedding = r.integer("embedding");
  o.leak = r.real("leak");
  checkpoint::check_sizes(r, what, {o.num_actions, o.encoder_hidden, o.embedding},
                          o.observation_shape);
}

}  // namespace ilpo::methods
