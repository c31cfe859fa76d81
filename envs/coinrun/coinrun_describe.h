#pragma once
/// What a CoinRun level contains, in words: for choosing levels by content
/// (`ilpo envs describe-level`) and for saying in a config which level it runs and why.

#include <string>
#include <vector>

#include "envs/coinrun/coinrun_level.h"

namespace ilpo::envs::coinrun {

/// Counts over one level.
struct LevelContents {
  int difficulty = 0;
  int sections = 0;
  int length = 0;  ///< columns from the spawn to the coin
  std::vector<int> pit_widths;
  int lava_pits = 0;
  int saws = 0;          ///< saw cells (in pits and on flat ground)
  int walkers = 0;       ///< walking enemies (in pits and on flat ground)
  int crates = 0;        ///< crate cells
  int highest_step = 0;  ///< the largest rise from one section to the next (or from the floor)
  /// Pits followed, in the section after them, by a saw or a walker on the ground: the paper's
  /// hard level has "a gap ... and a trap once the agent reaches the other side".
  int trapped_pits = 0;
};

LevelContents level_contents(const Level& level);

/// One line: seed, rules, difficulty, length, pits (widths), hazards, enemies, crates, coin.
std::string level_summary(const Level& level);

/// Several lines: the summary, then each section (columns, ground height, what it holds), each
/// hazard, enemy and crate stack with its cell, and the coin.
std::string describe_level(const Level& level);

}  // namespace ilpo::envs::coinrun
