#include "ilpo/nets/weight_init.h"

#include <cmath>

#include <torch/torch.h>

#include "ilpo/nets/mlp_generator.h"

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
  const auto glorot_zero_bias = [](torch::Tensor& weight, torch::Tensor& bias, int64_t fan_in,
                                   int64_t fan_out) {
    glorot_uniform(weight, fan_in, fan_out);
    if (bias.defined()) bias.zero_();
  };
  for (const auto& item : root.named_modules("", /*include_self=*/true)) {
    torch::nn::Module& m = *item.value();
    if (auto* linear = m.as<torch::nn::Linear>()) {
      glorot_zero_bias(linear->weight, linear->bias, linear->weight.size(1),
                       linear->weight.size(0));
    } else if (auto* conv = m.as<torch::nn::Conv2d>()) {
      conv->weight.normal_(0.0, kFilterStd);
      if (conv->bias.defined()) conv->bias.zero_();
    } else if (auto* deconv = m.as<torch::nn::ConvTranspose2d>()) {
      deconv->weight.normal_(0.0, kFilterStd);
      if (deconv->bias.defined()) deconv->bias.zero_();
    }
  }
  // The MLP generator's first layer is stored as two column blocks: redraw them with the whole
  // layer's fan-in (the loop above gave each block its own).
  for (const auto& item : root.named_modules("", /*include_self=*/true))
    if (auto* generator = item.value()->as<MlpGeneratorImpl>())
      generator->draw_first_layer(glorot_zero_bias);
}

}  // namespace ilpo::nets
