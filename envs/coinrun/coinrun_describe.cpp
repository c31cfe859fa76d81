#include "envs/coinrun/coinrun_describe.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ilpo::envs::coinrun {

namespace {

const char* danger_name(int danger) {
  return danger == 0 ? "lava" : danger == 1 ? "saws" : "enemies";
}

/// The enemy's cell: under procgen rules positions are centres, under the 2018 rules corners.
Cell enemy_cell(const Level& level, const EnemySpawn& e) {
  const float offset = level.rules == Rules::Procgen ? 0.5f : 0.0f;
  return {static_cast<int>(std::floor(e.x - offset)), static_cast<int>(std::floor(e.y - offset))};
}

bool in_columns(int x, int from, int width) {
  return x >= from && x < from + width;
}

/// Whether the section holds a saw or an enemy on its ground (not in a pit).
bool has_ground_hazard(const Level& level, const Section& s) {
  for (const Cell& c : level.saws)
    if (in_columns(c.x, s.x, s.width) && c.y == s.height) return true;
  for (const EnemySpawn& e : level.enemies) {
    const Cell c = enemy_cell(level, e);
    if (in_columns(c.x, s.x, s.width) && c.y == s.height) return true;
  }
  return false;
}

}  // namespace

LevelContents level_contents(const Level& level) {
  LevelContents c;
  c.difficulty = level.difficulty;
  c.sections = static_cast<int>(level.sections.size());
  c.length = level.coin.x - 1;
  int previous = 1;
  for (size_t i = 0; i < level.sections.size(); ++i) {
    const Section& s = level.sections[i];
    c.highest_step = std::max(c.highest_step, s.height - previous);
    previous = s.height;
    if (!s.pit) continue;
    c.pit_widths.push_back(s.pit_width);
    if (level.danger == 0) ++c.lava_pits;
    if (i + 1 < level.sections.size() && has_ground_hazard(level, level.sections[i + 1]))
      ++c.trapped_pits;
  }
  c.highest_step = std::max(c.highest_step, level.coin.y - previous);
  c.saws = static_cast<int>(level.saws.size());
  c.walkers = static_cast<int>(level.enemies.size());
  c.crates = static_cast<int>(level.crates.size());
  return c;
}

std::string level_summary(const Level& level) {
  const LevelContents c = level_contents(level);
  std::ostringstream out;
  out << "level " << level.seed << " ("
      << (level.rules == Rules::CoinRun2018      ? "coinrun2018"
          : level.mode == DistributionMode::Hard ? "procgen hard"
                                                 : "procgen easy")
      << "): difficulty " << c.difficulty << ", length " << c.length << ", " << c.sections
      << " sections, highest step " << c.highest_step << ", pits " << c.pit_widths.size();
  if (!c.pit_widths.empty()) {
    out << " (width";
    for (int w : c.pit_widths) out << " " << w;
    out << "; " << danger_name(level.danger) << ")";
  }
  out << ", trapped pits " << c.trapped_pits << ", saws " << c.saws << ", enemies " << c.walkers
      << ", crates " << c.crates << ", coin (" << level.coin.x << ", " << level.coin.y << ")";
  return out.str();
}

std::string describe_level(const Level& level) {
  std::ostringstream out;
  out << level_summary(level) << "\n";
  int previous = 1;
  for (const Section& s : level.sections) {
    out << "  section x " << s.x << "-" << s.x + s.width - 1 << ": ground height " << s.height
        << " (" << (s.height >= previous ? "+" : "") << s.height - previous << ")";
    previous = s.height;
    if (s.pit) {
      out << ", pit x " << s.pit_x << "-" << s.pit_x + s.pit_width - 1 << " (width " << s.pit_width
          << ") holding " << danger_name(level.danger);
      if (level.danger == 0) out << " " << s.lava_height << " high";
      if (s.stone_width > 0)
        out << ", stepping stone x " << s.stone_x << "-" << s.stone_x + s.stone_width - 1;
    } else {
      out << ", flat";
    }
    out << "\n";
  }
  for (const Cell& c : level.saws) out << "  saw at (" << c.x << ", " << c.y << ")\n";
  for (const EnemySpawn& e : level.enemies) {
    const Cell c = enemy_cell(level, e);
    out << "  enemy at (" << c.x << ", " << c.y << ")\n";
  }
  // Crate stacks: cells in one column, listed from the bottom.
  std::vector<Cell> crates = level.crates;
  std::sort(crates.begin(), crates.end(),
            [](const Cell& a, const Cell& b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  for (size_t i = 0; i < crates.size();) {
    size_t j = i + 1;
    while (j < crates.size() && crates[j].x == crates[i].x && crates[j].y == crates[j - 1].y + 1)
      ++j;
    out << "  crates at x " << crates[i].x << ", y " << crates[i].y << " (" << j - i << " high)\n";
    i = j;
  }
  out << "  coin at (" << level.coin.x << ", " << level.coin.y << ")\n";
  return out.str();
}

}  // namespace ilpo::envs::coinrun
