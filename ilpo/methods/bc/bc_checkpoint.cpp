#include "ilpo/methods/bc/bc_checkpoint.h"

#include <torch/torch.h>

#include "ilpo/checkpoint/checkpoint_format.h"
#include "ilpo/common/device.h"
#include "ilpo/methods/common/encoder_head_archive.h"
#include "ilpo/methods/saved_policy_network.h"

namespace ilpo::methods {
namespace {

torch::serialize::OutputArchive write_bc_options(const BcPolicyOptions& o) {
  torch::serialize::OutputArchive a;
  write_encoder_head_fields(a, o);
  return a;
}

BcPolicyOptions read_bc_options(checkpoint::Reader r) {
  BcPolicyOptions o;
  read_encoder_head_fields(r, "policy_options", o);
  return o;
}

}  // namespace

void save_bc_checkpoint(const std::string& path, const BcPolicy& policy) {
  torch::serialize::OutputArchive options = write_bc_options(policy->options());
  checkpoint::save_modules_checkpoint(path, kBcCheckpointFormat, "policy_options", options,
                                      {{"policy", policy.get()}});
}

BcPolicy load_bc_checkpoint(const std::string& path, const c10::Device& device) {
  return checkpoint::load_module<BcPolicy>(path, kBcCheckpointFormat, "policy_options", "policy",
                                           read_bc_options, device);
}

std::unique_ptr<SavedPolicy> load_bc_policy(const std::string& path, const std::string& device) {
  const c10::Device on = common::parse_device(device);
  return argmax_policy("bc", path, load_bc_checkpoint(path, on), on);
}

}  // namespace ilpo::methods
