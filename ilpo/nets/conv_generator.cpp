#include "ilpo/nets/conv_generator.h"

#include <torch/torch.h>

#include "base/input_error.h"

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
  const size_t levels = widths.size();
  for (size_t i = 0; i < levels; ++i) {
    // Kernel 4, stride 2, padding 1 doubles each side exactly.
    const auto deconv = [&](int64_t from) {
      return torch::nn::ConvTranspose2dOptions(from, widths[i], 4).stride(2).padding(1);
    };
    deconvs_.push_back(
        register_module("deconv" + std::to_string(i), torch::nn::ConvTranspose2d(deconv(in))));
    if (options.skip_connections && i > 0) {
      // Deconvolution i reads the encoder's level levels - 1 - i (its resolution).
      const int64_t skip_channels = layout_.channels[levels - 1 - i];
      skip_deconvs_.push_back(
          register_module("skip_deconv" + std::to_string(i),
                          torch::nn::ConvTranspose2d(deconv(skip_channels).bias(false))));
    }
    in = widths[i];
  }
}

torch::Tensor ConvGeneratorImpl::forward(const torch::Tensor& embedding,
                                         const std::vector<torch::Tensor>& skips) {
  const torch::Tensor all =
      torch::arange(options_.latents, embedding.options().dtype(torch::kInt64));
  return decode(embedding, all.unsqueeze(0).expand({embedding.size(0), options_.latents}), skips);
}

torch::Tensor ConvGeneratorImpl::first_level(const torch::Tensor& state, const torch::Tensor& table,
                                             const torch::Tensor& latents) {
  const int64_t batch = state.size(0), k = latents.size(1), c = state.size(1), h = state.size(2),
                w = state.size(3), l = table.size(1);
  torch::nn::ConvTranspose2d& deconv = deconvs_[0];
  if (!options_.split_first_layer) {
    const torch::Tensor latent = table.index_select(0, latents.reshape({-1}));  // B*K x l
    const torch::Tensor x =
        torch::cat({state.unsqueeze(1).expand({batch, k, c, h, w}),
                    latent.reshape({batch, k, l, 1, 1}).expand({batch, k, l, h, w})},
                   2)
            .reshape({batch * k, c + l, h, w});
    return deconv->forward(x);
  }
  // A transposed convolution is linear in its input's channels: the state's channels are
  // deconvolved once per row and each latent's tiled map once per latent, then added, instead
  // of deconvolving B x K concatenated copies.
  const torch::Tensor& weight = deconv->weight;  // (c + l) x out x 4 x 4
  const torch::Tensor from_state =
      torch::conv_transpose2d(state, weight.narrow(0, 0, c), deconv->bias, 2, 1);
  const torch::Tensor from_latents = torch::conv_transpose2d(
      table.reshape({table.size(0), l, 1, 1}).expand({table.size(0), l, h, w}),
      weight.narrow(0, c, l), {}, 2, 1);  // Z x out x 2h x 2w
  const torch::Tensor chosen = from_latents.index_select(0, latents.reshape({-1}));
  const int64_t out = from_state.size(1), h2 = from_state.size(2), w2 = from_state.size(3);
  return (chosen.view({batch, k, out, h2, w2}) + from_state.unsqueeze(1))
      .view({batch * k, out, h2, w2});
}

torch::Tensor ConvGeneratorImpl::decode(const torch::Tensor& embedding,
                                        const torch::Tensor& latents,
                                        const std::vector<torch::Tensor>& skips) {
  check_decode_latents(embedding, latents);
  const double leak = options_.leak;
  const int64_t batch = embedding.size(0), k = latents.size(1);
  const int64_t c = layout_.embedding_shape[0], h = layout_.embedding_shape[1],
                w = layout_.embedding_shape[2];
  // fc_latent applied to eye(Z) is its weight's transpose plus the bias: Z x latent_embedding.
  const torch::Tensor table = torch::leaky_relu(fc_latent->weight.t() + fc_latent->bias, leak);
  const torch::Tensor state = torch::leaky_relu(embedding, leak).reshape({batch, c, h, w});
  const size_t levels = deconvs_.size();
  if (options_.skip_connections && skips.size() != levels - 1)
    throw InputError("conv generator: skip connections need the encoder's " +
                     std::to_string(levels - 1) + " level maps, got " +
                     std::to_string(skips.size()));
  torch::Tensor x;
  for (size_t i = 0; i < levels; ++i) {
    torch::Tensor y = i == 0 ? first_level(state, table, latents) : deconvs_[i]->forward(x);
    if (options_.skip_connections && i > 0) {
      // The skip's part depends on the state alone: computed once per row, added to its K.
      const torch::Tensor from_skip = skip_deconvs_[i - 1]->forward(skips[levels - 1 - i]);
      y = (y.view({batch, k, y.size(1), y.size(2), y.size(3)}) + from_skip.unsqueeze(1))
              .view({batch * k, y.size(1), y.size(2), y.size(3)});
    }
    x = i + 1 < levels ? torch::leaky_relu(y, leak) : y;
  }
  const auto& out = options_.output_shape;
  return x.reshape({batch, k, out[0], out[1], out[2]});
}

}  // namespace ilpo::nets
