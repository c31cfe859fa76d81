#pragma once
/// Geometry shared by the convolutional encoder and the deconvolutional generator: a stack of
/// 4x4 stride-2 convolutions (padding 1) halves the image at every level, and the generator
/// mirrors the stack back up. No LibTorch here.

#include <cstdint>
#include <vector>

namespace ilpo::nets {

/// The paper's widths for an H x W image: 30, 60, 120, 120, ... with as many stride-2 levels as
/// take the smaller side down to 2 (128 x 128: Conv30 -> 60 -> 120 -> 120 -> 120 -> 120; 64 x 64
/// has one 120 fewer). Throws ilpo::InputError when the side is not a power of two >= 4.
std::vector<int64_t> default_conv_channels(int64_t height, int64_t width);

/// What a conv stack of `channels` does to an image of shape {C, H, W}.
struct ConvLayout {
  std::vector<int64_t> input_shape;      ///< {C, H, W}
  std::vector<int64_t> channels;         ///< output channels of each level (encoder order)
  std::vector<int64_t> embedding_shape;  ///< {channels.back(), H / 2^L, W / 2^L}
  int64_t embedding_size() const;        ///< product of embedding_shape
  /// The generator's deconvolution widths: the encoder's widths reversed without its deepest,
  /// then the image's channels (128 x 128: Deconv120 -> 120 -> 120 -> 60 -> 30 -> C).
  std::vector<int64_t> decoder_channels() const;
};

/// Checks `input_shape` ({C, H, W}, both sides divisible by 2^levels) and fills the layout;
/// empty `channels` means default_conv_channels. Throws ilpo::InputError naming `who`.
ConvLayout conv_layout(const std::vector<int64_t>& input_shape, std::vector<int64_t> channels,
                       const char* who);

}  // namespace ilpo::nets
