#pragma once
/// Level generation of the original CoinRun (OpenAI, 2018; openai/coinrun, coinrun/coinrun.cpp,
/// game type "standard"): `rules: coinrun2018`.
///
/// The layout is drawn from std::mt19937 seeded with the level seed before anything else (the
/// themes come after it), so a level's grid, hazards and coin match the 2018 game's exactly:
/// difficulty randn(3) + 1 per level (3, without a draw, with `high_difficulty`), then the
/// section walk shared with procgen's generator (coinrun_layout.h). What differs from procgen's:
/// no distribution modes (walkers on flat ground at every difficulty, and the colour themes are
/// always drawn); pits hold saws or walkers on their floor as cells, crates in [x + 1, x + dx - 1];
/// no enemy barriers (walkers turn at ledges instead); one wall column right of the coin rather
/// than walls to the world's edge. Saw and walker cells then become monsters, each drawing a
/// sprite theme (a walker with a wall beside it is dropped); then the agent's, the ground's and
/// the background's themes are drawn. Positions are cell corners: a walker at cell (x, y) starts
/// at (x, y) with vx 0.01.

#include <cstdint>

#include "envs/coinrun/coinrun_level.h"

namespace ilpo::envs::coinrun {

constexpr int kNum2018Backgrounds = 34;  ///< the 2018 game's background images (drawn, not shown)
constexpr int kNum2018WalkerThemes = 9;  ///< slimeBlock ... wormPink

/// The 2018 game's level for `seed`; `high_difficulty` fixes the difficulty at 3.
Level generate_level_2018(uint32_t seed, bool high_difficulty);

}  // namespace ilpo::envs::coinrun
