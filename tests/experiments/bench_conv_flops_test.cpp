// The conv step-1 FLOP count behind `ilpo bench train --only conv`'s arithmetic bound, against a
// count made by hand from the networks' shapes.
#include <catch2/catch.hpp>

#include "base/input_error.h"
#include "experiments/cli/bench_conv_flops.h"

TEST_CASE("the conv step-1 FLOP count matches a hand count at 64x64", "[bench_train]") {
  // 64x64: E_p 3 -> 30 -> 60 -> 120 -> 120 -> 120 (outputs 32^2 ... 2^2); G's first level reads
  // E_p(s)'s 120 channels once per row and the latent's 120 once per latent at 2x2, then writes
  // 120 -> 60 -> 30 -> 3 (inputs 4^2 ... 32^2), with skips from E_p's 4x4x120, 8x8x120,
  // 16x16x60 and 32x32x30 maps. 32 FLOPs per pixel and channel pair:
  //   E_p per row: 2,949,120 + 14,745,600 + 14,745,600 + 7,372,800 + 1,843,200 = 41,656,320,
  //     forward and backward without the image's gradient: 3 x 41,656,320 - 2,949,120;
  //   G's first level: 4 x 120 x 120 x 32 = 1,843,200 per row and as much per latent;
  //   a decoded frame above it: 7,372,800 + 14,745,600 + 14,745,600 + 2,949,120 = 39,813,120;
  //   a row's skips: 7,372,800 + 14,745,600 + 14,745,600 + 2,949,120 = 39,813,120.
  // Batch 100, |Z| = 7: E_p, then G over all 700 latents, then G's 100 winners three times.
  const double pass = 100.0 * 1843200 + 7.0 * 1843200 + 100.0 * 39813120;
  const double expected =
      100.0 * 122019840 + (700.0 * 39813120 + pass) + 3.0 * (100.0 * 39813120 + pass);
  CHECK(expected == Approx(68729241600.0));
  CHECK(ilpo::cli::conv_step1_flops(64, 7, 100, 120) == Approx(expected).epsilon(1e-12));
  // 128x128: four times the pixels at every level but G's 2x2 first one, and one 120-channel
  // level more in E_p and G: a little over four times the work.
  const double large = ilpo::cli::conv_step1_flops(128, 7, 100, 120);
  CHECK(large > 4.0 * expected);
  CHECK(large < 4.2 * expected);
  CHECK_THROWS_AS(ilpo::cli::conv_step1_flops(48, 7, 100, 120), ilpo::InputError);
}
