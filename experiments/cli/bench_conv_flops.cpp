#include "experiments/cli/bench_conv_flops.h"

#include <vector>

#include "ilpo/nets/conv_layout.h"

namespace ilpo::cli {

double conv_step1_flops(int64_t size, int64_t latents, int64_t batch, int64_t latent_embedding) {
  const nets::ConvLayout layout = nets::conv_layout({3, size, size}, {}, "bench conv");
  const std::vector<int64_t>& channels = layout.channels;
  const std::vector<int64_t> widths = layout.decoder_channels();
  const size_t levels = channels.size();
  const auto level_flops = [](int64_t side, int64_t in, int64_t out) {
    return 2.0 * 16.0 * static_cast<double>(side * side) * static_cast<double>(in * out);
  };
  double encoder = 0.0;  // forward and backward, per row
  for (size_t i = 0; i < levels; ++i) {
    const double f = level_flops(size >> (i + 1), i == 0 ? 3 : channels[i - 1], channels[i]);
    encoder += i == 0 ? 2.0 * f : 3.0 * f;  // the image needs no gradient
  }
  // G: the first deconvolution split (GeneratorOptions::split_first_layer) into a part per row
  // (E_p(s)'s channels) and one per latent (its tiled embedding); the levels above it per
  // decoded frame, their skips per row.
  const int64_t bottom = size >> levels;
  const double first_per_row = level_flops(bottom, channels.back(), widths[0]);
  const double first_per_latent = level_flops(bottom, latent_embedding, widths[0]);
  double frame = 0.0, skips = 0.0;
  for (size_t i = 1; i < levels; ++i) {
    const int64_t side = size >> (levels - i);  // the level's input side
    frame += level_flops(side, widths[i - 1], widths[i]);
    skips += level_flops(side, channels[levels - 1 - i], widths[i]);
  }
  const double b = static_cast<double>(batch), z = static_cast<double>(latents);
  const double per_pass = b * first_per_row + z * first_per_latent + b * skips;
  const double every_latent = b * z * frame + per_pass;
  const double winners = 3.0 * (b * frame + per_pass);
  return b * encoder + every_latent + winners;
}

}  // namespace ilpo::cli
