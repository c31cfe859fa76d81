#include "ilpo/methods/lapo/lapo_checkpoint.h"

#include <torch/torch.h>

#include "ilpo/checkpoint/checkpoint_format.h"
#include "ilpo/common/device.h"
#include "ilpo/methods/saved_policy_network.h"

namespace ilpo::methods {
namespace {

torch::serialize::OutputArchive write_lapo_options(const LapoNetworkOptions& o) {
  torch::serialize::OutputArchive a;
  a.write("state_dim", o.state_dim);
  a.write("num_actions", o.num_actions);
  a.write("hidden", o.hidden);
  a.write("decoder_hidden1", o.decoder_hidden1);
  a.write("decoder_hidden2", o.decoder_hidden2);
  a.write("decoder_reads_state", o.decoder_reads_state);
  a.write("leak", o.leak);
  a.write("latent_dim", o.quantizer.dim);
  a.write("num_codebooks", o.quantizer.num_codebooks);
  a.write("codebook_size", o.quantizer.codebook_size);
  a.write("commitment_cost", o.quantizer.commitment_cost);
  a.write("ema", o.quantizer.ema);
  a.write("ema_decay", o.quantizer.ema_decay);
  a.write("ema_epsilon", o.quantizer.ema_epsilon);
  return a;
}

LapoNetworkOptions read_lapo_options(checkpoint::Reader r) {
  LapoNetworkOptions o;
  o.state_dim = r.integer("state_dim");
  o.num_actions = r.integer("num_actions");
  o.hidden = r.integer("hidden");
  o.decoder_hidden1 = r.integer("decoder_hidden1");
  o.decoder_hidden2 = r.integer("decoder_hidden2");
  o.decoder_reads_state = r.boolean("decoder_reads_state");
  o.leak = r.real("leak");
  o.quantizer.dim = r.integer("latent_dim");
  o.quantizer.num_codebooks = r.integer("num_codebooks");
  o.quantizer.codebook_size = r.integer("codebook_size");
  o.quantizer.commitment_cost = r.real("commitment_cost");
  o.quantizer.ema = r.boolean("ema");
  o.quantizer.ema_decay = r.real("ema_decay");
  o.quantizer.ema_epsilon = r.real("ema_epsilon");
  checkpoint::check_sizes(r, "network_options",
                          {o.num_actions, o.hidden, o.decoder_hidden1, o.decoder_hidden2,
                           o.quantizer.dim, o.quantizer.num_codebooks, o.quantizer.codebook_size},
                          {o.state_dim});
  return o;
}

}  // namespace

void save_lapo_checkpoint(const std::string& path, const LapoNetworkOptions& options,
                          const LapoNetworks& networks) {
  torch::serialize::OutputArchive written = write_lapo_options(options);
  checkpoint::save_modules_checkpoint(path, kLapoCheckpointFormat, "network_options", written,
                                      {{"inverse_model", networks.inverse.get()},
                                       {"forward_model", networks.forward.get()},
                                       {"latent_policy", networks.policy.get()},
                                       {"decoder", networks.decoder.get()}});
}

std::unique_ptr<SavedPolicy> load_lapo_policy(const std::string& path, const std::string& device) {
  const c10::Device on = common::parse_device(device);
  LapoNetworkOptions options;
  const auto read = [&options](checkpoint::Reader r) { return options = read_lapo_options(r); };
  LapoLatentPolicy policy = checkpoint::load_module<LapoLatentPolicy>(
      path, kLapoCheckpointFormat, "network_options", "latent_policy", read, on);
  LapoDecoder decoder = checkpoint::load_module<LapoDecoder>(
      path, kLapoCheckpointFormat, "network_options", "decoder", read, on);
  return make_saved_policy("lapo", path, {options.state_dim}, options.num_actions, on,
                           [policy, decoder](const torch::Tensor& s) mutable {
                             return decoder->forward(policy->forward(s), s).argmax(1);
                           });
}

}  // namespace ilpo::methods
