// The conv step-1 FLOP count behind `ilpo bench train --only conv`'s arithmetic bound, against a
// count made by hand from the networks' shapes.
#include <catch2/catch.hpp>

#include "base/input_error.h"
#include "experiments/cli/bench_conv_flops.h"

TEST_CASE("the conv step-1 FLOP count matches a hand count at 64x64", "[bench_train]") {
  // 64x64: E_p 3 -> 30 -> 60 -> 120 -> 120 -> 120 (outputs 32^2 ... 2^2); G reads 120 + 120
  // channels at 2x2 and writes 120 -> 120 -> 60 -> 30 -> 3 (inputs 2^2 ... 32^2), with skips from
  // E_p's 4x4x120, 8x8x120, 16x16x60 and 32x32x30 maps. 32 FLOPs per pixel and channel pair:
  //   E_p per row: 2,949,120 + 14,745,600 + 14,745,600 + 7,372,800 + 1,843,200 = 41,656,320,
  //     forward and backward without the image's gradient: 3 x 41,656,320 - 2,949,120;
  //   a decoded frame: 3,686,400 + 7,372,800 + 14,745,600 + 14,745,600 + 2,949,120 = 43,499,520;
  //   a row's skips: 7,372,800 + 14,745,600 + 14,745,600 + 2,949,120 = 39,813,120.
  // Batch 100, |Z| = 7: 100 x 122,019,840 + 700 x 43,499,520 + 100 x 39,813,120
  //   + 3 x 100 x (43,499,520 + 39,813,120).
  const double expected = 100.0 * 122019840 + 700.0 * 43499520 + 100.0 * 39813120 +
                          3.0 * 100.0 * (43499520.0 + 39813120.0);
  CHECK(expected == Approx(71626752000.0));
  CHECK(ilpo::cli::conv_step1_flops(64, 7, 100, 120) == Approx(expected).epsilon(1e-12));
  // 128x128: four times the pixels at every level, plus one small level at the bottom; the
  // first decoder level then reads 120 + 120 channels at 2x2 again, not 4x4.
  CHECK(ilpo::cli::conv_step1_flops(128, 7, 100, 120) == Approx(4.0 * expected).epsilon(0.01));
  CHECK_THROWS_AS(ilpo::cli::conv_step1_flops(48, 7, 100, 120), ilpo::InputError);
}
