#include "ilpo/methods/bco/bco_checkpoint.h"

#include <torch/torch.h>

#include "ilpo/checkpoint/checkpoint_format.h"
#include "ilpo/common/device.h"
#include "ilpo/methods/common/encoder_head_archive.h"
#include "ilpo/methods/saved_policy_network.h"

namespace ilpo::methods {
namespace {

// Both networks are built from the same options (bco_networks.h), written once.
torch::serialize::OutputArchive write_bco_options(const BcoNetworkOptions& o) {
  torch::serialize::OutputArchive a;
  write_encoder_head_fields(a, o);
  a.write("hidden1", o.hidden1);
  a.write("hidden2", o.hidden2);
  a.write("conv_channels", c10::IValue(o.conv_channels));
  return a;
}

BcoNetworkOptions read_bco_options(checkpoint::Reader r) {
  BcoNetworkOptions o;
  read_encoder_head_fields(r, "network_options", o);
  o.hidden1 = r.integer("hidden1");
  o.hidden2 = r.integer("hidden2");
  o.conv_channels = r.ints("conv_channels");
  checkpoint::check_sizes(r, "network_options", {o.hidden1, o.hidden2}, o.observation_shape);
  for (const int64_t c : o.conv_channels) checkpoint::check_sizes(r, "conv_channels", {c}, {1});
  return o;
}

}  // namespace

void save_bco_checkpoint(const std::string& path, const BcoPolicy& policy,
                         const InverseDynamics& inverse) {
  torch::serialize::OutputArchive options = write_bco_options(policy->options());
  checkpoint::save_modules_checkpoint(
      path, kBcoCheckpointFormat, "network_options", options,
      {{"policy", policy.get()}, {"inverse_dynamics", inverse.get()}});
}

BcoPolicy load_bco_checkpoint_policy(const std::string& path, const c10::Device& device) {
  return checkpoint::load_module<BcoPolicy>(path, kBcoCheckpointFormat, "network_options", "policy",
                                            read_bco_options, device);
}

std::unique_ptr<SavedPolicy> load_bco_policy(const std::string& path, const std::string& device) {
  const c10::Device on = common::parse_device(device);
  return argmax_policy("bco", path, load_bco_checkpoint_policy(path, on), on);
}

}  // namespace ilpo::methods
