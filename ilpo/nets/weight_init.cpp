#include "ilpo/nets/weight_init.h"

#include <cmath>

#include <torch/torch.h>

namespace ilpo::nets {
namespace {

// Glorot uniform: U(-b, b) with b = sqrt(6 / (fan_in + fan_out)), fans of the whole layer.
void glorot_uniform(torch::Tensor& weight, int64_t fan_in, int64_t fan_out) {
  const double bound = std::sqrt(6.0 / static_cast<double>(fan_in + fan_out));
  weight.uniform_(-bound, bound);
}

constexpr double kFilterStd = 0.02;  // the authors' conv and deconv filters (pix2pix's)

}  // namespace

void initialize_weights(torch::nn::Module& root, WeightInit init) {
  if (init == WeightInit::Default) return;
  torch::NoGradGuard no_grad;
  // The MLP generator's first layer W [E; l] + b is stored as fc_hidden_state (W_E, b) and
  // fc_hidden_latent (W_l): both blocks get the bound of the whole layer's fan-in.
  for (const auto& item : root.named_modules("", /*include_self=*/true)) {
    const std::string& name = item.key();
    torch::nn::Module& m = *item.value();
    if (auto* linear = m.as<torch::nn::Linear>()) {
      int64_t fan_in = linear->weight.size(1);
      const int64_t fan_out = linear->weight.size(0);
      const auto ends_with = [&](const std::string& suffix) {
        return name.size() >= suffix.size() &&
               name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
      };
      if (ends_with("fc_hidden_state") || ends_with("fc_hidden_latent")) {
        const std::string parent = name.substr(0, name.rfind('.') + 1);
        const auto other = root.named_modules("", true);
        const std::string sibling =
            parent + (ends_with("fc_hidden_state") ? "fc_hidden_latent" : "fc_hidden_state");
        if (const auto* found = other.find(sibling))
          fan_in += (*found)->as<torch::nn::Linear>()->weight.size(1);
      }
      glorot_uniform(linear->weight, fan_in, fan_out);
      if (linear->bias.defined()) linear->bias.zero_();
    } else if (auto* conv = m.as<torch::nn::Conv2d>()) {
      conv->weight.normal_(0.0, kFilterStd);
      if (conv->bias.defined()) conv->bias.zero_();
    } else if (auto* deconv = m.as<torch::nn::ConvTranspose2d>()) {
      deconv->weight.normal_(0.0, kFilterStd);
      if (deconv->bias.defined()) deconv->bias.zero_();
    }
  }
}

}  // namespace ilpo::nets
