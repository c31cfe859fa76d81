#include "ilpo/nets/conv_layout.h"

#include <algorithm>
#include <string>

#include "envs/env_spec.h"
#include "base/input_error.h"

namespace ilpo::nets {

std::vector<int64_t> default_conv_channels(int64_t height, int64_t width) {
  const int64_t side = std::min(height, width);
  if (side < 4 || (side & (side - 1)) != 0)
    throw InputError("conv nets: image side " + std::to_string(side) +
                     " is not a power of two >= 4 (the default stack halves it down to 2)");
  std::vector<int64_t> channels;
  int64_t width_now = 30;
  for (int64_t s = side; s > 2; s /= 2) {
    channels.push_back(width_now);
    width_now = std::min<int64_t>(width_now * 2, 120);
  }
  return channels;
}

int64_t ConvLayout::embedding_size() const {
  int64_t size = 1;
  for (int64_t d : embedding_shape) size *= d;
  return size;
}

std::vector<int64_t> ConvLayout::decoder_channels() const {
  std::vector<int64_t> out(channels.rbegin() + 1, channels.rend());
  out.push_back(input_shape[0]);
  return out;
}

ConvLayout conv_layout(const std::vector<int64_t>& input_shape, std::vector<int64_t> channels,
                       const char* who) {
  if (input_shape.size() != 3 || input_shape[0] < 1)
    throw InputError(std::string(who) + ": input shape " + envs::shape_text(input_shape) +
                     " is not an image {C, H, W}");
  if (channels.empty()) channels = default_conv_channels(input_shape[1], input_shape[2]);
  for (int64_t c : channels)
    if (c < 1) throw InputError(std::string(who) + ": conv channels must be >= 1");
  const int64_t scale = int64_t{1} << channels.size();
  if (input_shape[1] % scale != 0 || input_shape[2] % scale != 0 || input_shape[1] < scale ||
      input_shape[2] < scale)
    throw InputError(std::string(who) + ": image " + envs::shape_text(input_shape) +
                     " cannot pass " + std::to_string(channels.size()) +
                     " stride-2 levels (sides must divide by " + std::to_string(scale) + ")");
  ConvLayout layout;
  layout.input_shape = input_shape;
  layout.channels = channels;
  layout.embedding_shape = {channels.back(), input_shape[1] / scale, input_shape[2] / scale};
  return layout;
}

}  // namespace ilpo::nets
