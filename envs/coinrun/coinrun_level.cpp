#include "envs/coinrun/coinrun_level.h"

#include <stdexcept>

#include "envs/coinrun/coinrun_layout.h"

namespace ilpo::envs::coinrun {

namespace {

/// procgen's level building: its fill helpers (coinrun_layout.h's GridPainter over the tiles),
/// and the Painter that the shared section walk places procgen's hazards with.
class Builder {
 public:
  Builder(uint32_t seed, DistributionMode mode) : grid_(seed, level_.tiles) {
    level_.seed = seed;
    level_.mode = mode;
    level_.tiles.fill(Tile::Space);
    level_.objects.fill(0);
  }

  // The Painter of coinrun_layout.h.
  int randn(int n) { return grid_.randn(n); }
  void ground(int x, int y, int dx, int dy) {
    grid_.fill_block_top(x, y, dx, dy, Tile::WallMid, Tile::WallTop);
  }
  void pit_hazard(int danger, int x, int width, int lava_height) {
    if (danger == 0) {
      grid_.fill_block_top(x, 1, width, lava_height, Tile::LavaMid, Tile::LavaTop);
    } else if (danger == 1) {
      for (int i = 0; i < width; ++i) saw(x + i, 1);
    } else {
      for (int i = 0; i < width; ++i) enemy(x + i, 1);
    }
  }
  void saw(int x, int y) { level_.add_saw(x, y); }
  bool flat_enemies() const { return level_.mode != DistributionMode::Easy; }
  void enemy(int x, int y) {
    const float vx = 0.15f * static_cast<float>(randn(2) * 2 - 1);  // coinrun.md: +-0.15
    level_.add_enemy(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, vx);
    level_.enemies.back().theme = randn(kNumEnemyThemes);
  }
  int crate_span(int dx) const { return dx - 2; }
  void crate(int x, int y) {
    randn(4);  // procgen draws the crate's sprite theme here; kept for the stream order
    level_.add_crate(x, y);
  }
  /// Invisible barriers at both ends of the section's surface turn enemies around.
  void section_done(int x, int y, int dx) {
    if (!is_wall(level_.tile(x - 1, y))) grid_.set(x - 1, y, Tile::EnemyBarrier);
    grid_.set(x + dx, y, Tile::EnemyBarrier);
  }

  /// procgen's init_floor_and_walls.
  void frame() { grid_.frame(Tile::WallTop, Tile::WallMid); }
  void generate();
  Level take() { return std::move(level_); }

 private:
  Level level_;
  GridPainter<Tile> grid_;
};

void Builder::generate() {
  // Themes first, as procgen's game_reset does; easy mode keeps one fixed theme.
  const int background = randn(kNumBackgrounds);
  if (level_.mode == DistributionMode::Hard) {
    level_.theme.background = background;
    level_.theme.agent = randn(kNumAgentThemes);
    level_.theme.wall = randn(kNumWallThemes);
  }

  frame();
  level_.difficulty = randn(3) + 1;  // generate_coin_to_the_right
  const Cell coin = walk_sections(*this, level_);
  grid_.set(coin.x, coin.y, Tile::Coin);
  level_.coin = coin;
  ground(coin.x, 0, 1, coin.y);
  grid_.fill(coin.x + 1, 0, kWorldWidth - coin.x - 1, kWorldHeight, Tile::WallMid);
}

void add_object(Level& level, int x, int y, uint8_t bit, std::vector<Cell>& list) {
  uint8_t& cell = level.objects[y * kWorldWidth + x];
  if (!(cell & bit)) list.push_back({x, y});
  cell |= bit;
}

}  // namespace

void Level::add_crate(int x, int y) {
  add_object(*this, x, y, kCrateBit, crates);
}
void Level::add_saw(int x, int y) {
  add_object(*this, x, y, kSawBit, saws);
}
void Level::add_enemy(float x, float y, float vx) {
  if (enemies.size() >= static_cast<size_t>(kMaxEnemies))
    throw std::logic_error("coinrun: more enemies than kMaxEnemies");
  EnemySpawn e;
  e.x = x;
  e.y = y;
  e.vx = vx;
  enemies.push_back(e);
}

Level empty_level() {
  Builder builder(0, DistributionMode::Easy);
  builder.frame();
  Level level = builder.take();
  level.coin = {kWorldWidth - 2, 1};
  level.set_tile(level.coin.x, level.coin.y, Tile::Coin);
  return level;
}

Level generate_level(uint32_t seed, DistributionMode mode) {
  Builder builder(seed, mode);
  builder.generate();
  return builder.take();
}

}  // namespace ilpo::envs::coinrun
