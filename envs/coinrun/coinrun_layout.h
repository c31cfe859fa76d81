#pragma once
/// What CoinRun's two level generators share: a grid painter over mt19937 draws, and the walk
/// over ground sections (`generate_coin_to_the_right` in both the 2018 game, openai/coinrun's
/// coinrun/coinrun.cpp, and procgen's src/games/coinrun.cpp, which descends from it). The walk
/// draws the same values in the same order under both rules; where they differ (what a pit holds,
/// the crates' range, whether flat ground gets an enemy, procgen's enemy barriers, and every draw
/// a hazard makes when it is placed) the generator passes a Painter that decides:
///
///   int randn(int n);                                  // the next draw mod n
///   void ground(int x, int y, int dx, int dy);         // solid block, top row a surface
///   void pit_hazard(int danger, int x, int width, int lava_height);  // at the pit's floor
///   void saw(int x, int y);                            // on flat ground
///   bool flat_enemies() const;                         // whether flat ground gets enemies
///   void enemy(int x, int y);
///   int crate_span(int dx) const;                      // crates in [x + 1, x + crate_span(dx)]
///   void crate(int x, int y);
///   void section_done(int x, int y, int dx);           // after each section
///
/// Header-only: the painters are the generators' own classes.

#include <array>
#include <cstdint>
#include <random>

#include "envs/coinrun/coinrun_level.h"

namespace ilpo::envs::coinrun {

/// A kWorldWidth x kWorldHeight grid of T with the fills both generators use, and their draws:
/// randn(n) is mt19937's next output mod n (the 2018 game's randint(0, n), procgen's randn).
template <class T>
class GridPainter {
 public:
  using Grid = std::array<T, kWorldWidth * kWorldHeight>;

  GridPainter(uint32_t seed, Grid& cells) : gen_(seed), cells_(cells) {}

  int randn(int n) { return static_cast<int>(gen_() % static_cast<uint32_t>(n)); }

  T get(int x, int y) const { return cells_[y * kWorldWidth + x]; }
  void set(int x, int y, T t) {
    if (x >= 0 && y >= 0 && x < kWorldWidth && y < kWorldHeight) cells_[y * kWorldWidth + x] = t;
  }
  void fill(int x, int y, int dx, int dy, T t) {
    for (int i = x; i < x + dx; ++i)
      for (int j = y; j < y + dy; ++j) set(i, j, t);
  }
  /// dy - 1 rows of `mid` under one row of `top` (fill_block_top in both games).
  void fill_block_top(int x, int y, int dx, int dy, T mid, T top) {
    fill(x, y, dx, dy - 1, mid);
    fill(x, y + dy - 1, dx, 1, top);
  }
  /// The world's frame: a floor surface, then walls left, right and at the top.
  void frame(T floor, T side) {
    fill(0, 0, kWorldWidth, 1, floor);
    fill(0, 0, 1, kWorldHeight, side);
    fill(kWorldWidth - 1, 0, 1, kWorldHeight, side);
    fill(0, kWorldHeight - 1, kWorldWidth, 1, side);
  }

 private:
  std::mt19937 gen_;
  Grid& cells_;
};

namespace detail {

template <class Painter>
void pit_section(Painter& p, Level& level, int curr_x, int curr_y, int dx, Section& section) {
  int x1 = p.randn(3) + 1;
  int x2 = p.randn(3) + 1;
  int pit_width = dx - x1 - x2;
  if (pit_width > kMaxDx) {
    pit_width = kMaxDx;
    x2 = dx - x1 - pit_width;
  }
  p.ground(curr_x, 0, x1, curr_y);
  p.ground(curr_x + dx - x2, 0, x2, curr_y);
  const int lava_height = p.randn(curr_y - 3) + 1;
  p.pit_hazard(level.danger, curr_x + x1, pit_width, lava_height);
  section.pit = true;
  section.pit_x = curr_x + x1;
  section.pit_width = pit_width;
  section.lava_height = level.danger == 0 ? lava_height : 0;

  if (pit_width > 4) {  // a stepping stone at the surrounding ground's height
    int x3, w1;
    if (pit_width == 5) {
      x3 = 1 + p.randn(2);
      w1 = 1 + p.randn(2);
    } else if (pit_width == 6) {
      x3 = 2 + p.randn(2);
      w1 = 1 + p.randn(2);
    } else {
      x3 = 2 + p.randn(2);
      const int x4 = 2 + p.randn(2);
      w1 = pit_width - x3 - x4;
    }
    p.ground(curr_x + x1 + x3, curr_y - 1, w1, 1);
    section.stone_x = curr_x + x1 + x3;
    section.stone_width = w1;
  }
}

template <class Painter>
void flat_section(Painter& p, const Level& level, int curr_x, int curr_y, int dx) {
  const int dif = level.difficulty;
  p.ground(curr_x, 0, dx, curr_y);
  int ob1_x = -1, ob2_x = -1;
  if (p.randn(10) < 2 * dif && dx > 3) {
    ob1_x = curr_x + p.randn(dx - 2) + 1;
    p.saw(ob1_x, curr_y);
  }
  // Both games draw randn(10) before any other test, so the stream does not depend on them.
  if (p.randn(10) < dif && dx > 3 && kMaxDx >= 4 && p.flat_enemies()) {
    ob2_x = curr_x + p.randn(dx - 2) + 1;
    p.enemy(ob2_x, curr_y);
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int crate_x = curr_x + p.randn(p.crate_span(dx)) + 1;
    if (p.randn(2) == 1 && ob1_x != crate_x && ob2_x != crate_x) {
      const int pile_height = p.randn(3) + 1;
      for (int j = 0; j < pile_height; ++j) p.crate(crate_x, curr_y + j);
    }
  }
}

}  // namespace detail

/// The section walk from x = 5 on the floor: `level.difficulty` must be set; sets level.danger,
/// num_sections and sections. Returns the coin's cell (the column after the last section, at the
/// last section's height); the caller places the coin and closes the world.
template <class Painter>
Cell walk_sections(Painter& p, Level& level) {
  const int dif = level.difficulty;
  const int num_sections = p.randn(dif) + dif;
  int curr_x = 5;
  int curr_y = 1;
  level.danger = p.randn(3);
  for (int i = 0; i < num_sections; ++i) {
    if (curr_x + 15 >= kWorldWidth) break;
    ++level.num_sections;
    int dy = p.randn(4) + 1 + dif / 3;
    if (dy > kMaxDy) dy = kMaxDy;
    if (curr_y >= 20)
      dy = -dy;
    else if (curr_y >= 5 && p.randn(2) == 1)
      dy = -dy;
    const int dx = p.randn(2 * dif) + 3 + dif / 3;
    curr_y += dy;
    if (curr_y < 1) curr_y = 1;

    Section section;
    section.x = curr_x;
    section.width = dx;
    section.height = curr_y;
    const bool use_pit = dx > 7 && curr_y > 3 && p.randn(20) >= dif;
    if (use_pit)
      detail::pit_section(p, level, curr_x, curr_y, dx, section);
    else
      detail::flat_section(p, level, curr_x, curr_y, dx);
    level.sections.push_back(section);
    p.section_done(curr_x, curr_y, dx);
    curr_x += dx;
  }
  return {curr_x, curr_y};
}

}  // namespace ilpo::envs::coinrun
