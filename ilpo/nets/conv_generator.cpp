#include "ilpo/nets/conv_generator.h"

#include <torch/torch.h>

#include "envs/input_error.h"

namespace ilpo::nets {

ConvGeneratorImpl::ConvGeneratorImpl(const GeneratorOptions& options)
    : options_(options),
      layout_(conv_layout(options.output_shape, options.conv_channels, "conv generator")) {
  if (options.latents < 1) throw InputError("conv generator: latents must be at least 1");
  if (options.embedding != layout_.embedding_size())
    throw InputError("conv generator: embedding size " + std::to_string(options.embedding) +
                     " does not match the conv encoder's " +
                     std::to_string(layout_.embedding_size()));
  fc_latent =
      register_module("fc_latent", torch::nn::Linear(options.latents, options.latent_embedding));
  int64_t in = layout_.embedding_shape[0] + options.latent_embedding;
  const std::vector<int64_t> widths = layout_.decoder_channels();
  for (size_t i = 0; i < widths.size(); ++i) {
    // Kernel 4, stride 2, padding 1 doubles each side exactly.
    deconvs_.push_back(register_module(
        "deconv" + std::to_string(i),
        torch::nn::ConvTranspose2d(
            torch::nn::ConvTranspose2dOptions(in, widths[i], 4).stride(2).padding(1))));
    in = widths[i];
  }
}

torch::Tensor ConvGeneratorImpl::forward(const torch::Tensor& embedding) {
  const double leak = options_.leak;
  const int64_t batch = embedding.size(0), z = options_.latents;
  const int64_t c = layout_.embedding_shape[0], h = layout_.embedding_shape[1],
                w = layout_.embedding_shape[2], l = options_.latent_embedding;
  // fc_latent applied to eye(Z) is its weight's transpose plus the bias: Z x latent_embedding.
  const torch::Tensor latent = torch::leaky_relu(fc_latent->weight.t() + fc_latent->bias, leak);
  const torch::Tensor state = torch::leaky_relu(embedding, leak).reshape({batch, 1, c, h, w});
  torch::Tensor x = torch::cat({state.expand({batch, z, c, h, w}),
                                latent.reshape({1, z, l, 1, 1}).expand({batch, z, l, h, w})},
                               2)
                        .reshape({batch * z, c + l, h, w});
  for (size_t i = 0; i < deconvs_.size(); ++i) {
    x = deconvs_[i]->forward(x);
    if (i + 1 < deconvs_.size()) x = torch::leaky_relu(x, leak);
  }
  const auto& out = options_.output_shape;
  return x.reshape({batch, z, out[0], out[1], out[2]});
}

}  // namespace ilpo::nets
