#include "ilpo/data/image_frames.h"

namespace ilpo::data {

void hwc_to_chw_unit(const uint8_t* hwc, int64_t frames, const FrameShape& shape, float* chw) {
  const int64_t plane = shape.height * shape.width, c = shape.channels;
  constexpr float kScale = 1.0f / 255.0f;
  for (int64_t f = 0; f < frames; ++f, hwc += plane * c, chw += plane * c)
    for (int64_t ch = 0; ch < c; ++ch) {
      const uint8_t* in = hwc + ch;
      float* out = chw + ch * plane;
      for (int64_t p = 0; p < plane; ++p) out[p] = static_cast<float>(in[p * c]) * kScale;
    }
}

}  // namespace ilpo::data
