#pragma once
/// The one conversion from stored image frames (uint8, H x W x C, row-major, as environments and
/// datasets hold them) to what the conv networks read (float, C x H x W, scaled to [0, 1]).
/// No LibTorch here, so the data layer's loader threads can run it.

#include <cstdint>

namespace ilpo::data {

/// The layout of one stored frame.
struct FrameShape {
  int64_t height = 0;
  int64_t width = 0;
  int64_t channels = 0;
  int64_t size() const { return height * width * channels; }
};

/// Converts `frames` consecutive HWC uint8 frames at `hwc` into CHW floats value / 255 at `chw`.
void hwc_to_chw_unit(const uint8_t* hwc, int64_t frames, const FrameShape& shape, float* chw);

}  // namespace ilpo::data
