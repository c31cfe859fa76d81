// The variant-selecting factories declared in encoder.h and generator.h.
#include <torch/torch.h>

#include "ilpo/nets/encoder.h"
#include "ilpo/nets/generator.h"
#include "ilpo/nets/mlp_encoder.h"
#include "ilpo/nets/mlp_generator.h"

namespace ilpo::nets {

Encoder make_encoder(const EncoderOptions& options) {
  switch (options.kind) {
    case NetKind::Mlp:
      return Encoder(std::shared_ptr<EncoderImpl>(std::make_shared<MlpEncoderImpl>(options)));
    case NetKind::Conv:
      break;
  }
  throw InputError("encoder kind 'conv' is not implemented yet (use mlp)");
}

Generator make_generator(const GeneratorOptions& options) {
  switch (options.kind) {
    case NetKind::Mlp:
      return Generator(std::shared_ptr<GeneratorImpl>(std::make_shared<MlpGeneratorImpl>(options)));
    case NetKind::Conv:
      break;
  }
  throw InputError("generator kind 'conv' is not implemented yet (use mlp)");
}

}  // namespace ilpo::nets
