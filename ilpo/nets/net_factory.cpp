// The variant-selecting factories declared in encoder.h and generator.h.
#include <torch/torch.h>

#include "ilpo/nets/conv_encoder.h"
#include "ilpo/nets/conv_generator.h"
#include "ilpo/nets/encoder.h"
#include "ilpo/nets/generator.h"
#include "ilpo/nets/mlp_encoder.h"
#include "ilpo/nets/mlp_generator.h"

namespace ilpo::nets {

EncoderOptions make_encoder_options(NetKind kind, std::vector<int64_t> input_shape, int64_t hidden,
                                    int64_t embedding, double leak) {
  EncoderOptions o;
  o.kind = kind;
  o.input_shape = std::move(input_shape);
  o.hidden = hidden;
  o.embedding = embedding;
  o.leak = leak;
  return o;
}

Encoder make_encoder(const EncoderOptions& options) {
  switch (options.kind) {
    case NetKind::Mlp:
      return Encoder(std::shared_ptr<EncoderImpl>(std::make_shared<MlpEncoderImpl>(options)));
    case NetKind::Conv:
      return Encoder(std::shared_ptr<EncoderImpl>(std::make_shared<ConvEncoderImpl>(options)));
  }
  throw InputError("encoder: unknown network kind");
}

void check_decode_latents(const torch::Tensor& embedding, const torch::Tensor& latents) {
  if (latents.dim() != 2 || latents.size(0) != embedding.size(0) ||
      latents.scalar_type() != torch::kInt64)
    throw std::invalid_argument("generator decode: latents must be int64 B x K for B = " +
                                std::to_string(embedding.size(0)) + " embeddings");
}

Generator make_generator(const GeneratorOptions& options) {
  switch (options.kind) {
    case NetKind::Mlp:
      return Generator(std::shared_ptr<GeneratorImpl>(std::make_shared<MlpGeneratorImpl>(options)));
    case NetKind::Conv:
      return Generator(
          std::shared_ptr<GeneratorImpl>(std::make_shared<ConvGeneratorImpl>(options)));
  }
  throw InputError("generator: unknown network kind");
}

}  // namespace ilpo::nets
