#include "envs/coinrun/coinrun_level.h"

#include <random>
#include <stdexcept>

namespace ilpo::envs::coinrun {

namespace {

/// Level building on top of procgen's fill helpers; `randn` is procgen's RandGen::randn.
class Builder {
 public:
  Builder(uint32_t seed, DistributionMode mode) : gen_(seed) {
    level_.seed = seed;
    level_.mode = mode;
    level_.tiles.fill(Tile::Space);
    level_.objects.fill(0);
  }

  int randn(int n) { return static_cast<int>(gen_() % static_cast<uint32_t>(n)); }

  void fill(int x, int y, int dx, int dy, Tile t) {
    for (int i = x; i < x + dx; ++i)
      for (int j = y; j < y + dy; ++j) set(i, j, t);
  }
  void set(int x, int y, Tile t) {
    if (x >= 0 && y >= 0 && x < kWorldWidth && y < kWorldHeight)
      level_.tiles[y * kWorldWidth + x] = t;
  }
  /// procgen's fill_block_top: dy - 1 rows of `mid` under one row of `top`.
  void fill_block_top(int x, int y, int dx, int dy, Tile mid, Tile top) {
    fill(x, y, dx, dy - 1, mid);
    fill(x, y + dy - 1, dx, 1, top);
  }
  void ground(int x, int y, int dx, int dy) {
    fill_block_top(x, y, dx, dy, Tile::WallMid, Tile::WallTop);
  }
  void lava(int x, int y, int dx, int dy) {
    fill_block_top(x, y, dx, dy, Tile::LavaMid, Tile::LavaTop);
  }

  void saw(int x, int y) { level_.add_saw(x, y); }
  void crate(int x, int y) {
    randn(4);  // procgen draws the crate's sprite theme here; kept for the stream order
    level_.add_crate(x, y);
  }
  void enemy(int x, int y) {
    const float vx = 0.15f * static_cast<float>(randn(2) * 2 - 1);  // coinrun.md: +-0.15
    level_.add_enemy(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, vx);
    level_.enemies.back().theme = randn(kNumEnemyThemes);
  }

  /// procgen's init_floor_and_walls.
  void frame() {
    fill(0, 0, kWorldWidth, 1, Tile::WallTop);
    fill(0, 0, 1, kWorldHeight, Tile::WallMid);
    fill(kWorldWidth - 1, 0, 1, kWorldHeight, Tile::WallMid);
    fill(0, kWorldHeight - 1, kWorldWidth, 1, Tile::WallMid);
  }
  void generate();
  Level take() { return std::move(level_); }

 private:
  void pit_section(int curr_x, int curr_y, int dx);
  void flat_section(int curr_x, int curr_y, int dx, bool allow_monsters);

  std::mt19937 gen_;
  Level level_;
};

void Builder::pit_section(int curr_x, int curr_y, int dx) {
  int x1 = randn(3) + 1;
  int x2 = randn(3) + 1;
  int pit_width = dx - x1 - x2;
  if (pit_width > kMaxDx) {
    pit_width = kMaxDx;
    x2 = dx - x1 - pit_width;
  }
  ground(curr_x, 0, x1, curr_y);
  ground(curr_x + dx - x2, 0, x2, curr_y);

  const int lava_height = randn(curr_y - 3) + 1;
  if (level_.danger == 0) {
    lava(curr_x + x1, 1, pit_width, lava_height);
  } else if (level_.danger == 1) {
    for (int i = 0; i < pit_width; ++i) saw(curr_x + x1 + i, 1);
  } else {
    for (int i = 0; i < pit_width; ++i) enemy(curr_x + x1 + i, 1);
  }

  if (pit_width > 4) {  // a floating stepping stone at the surrounding ground's height
    int x3, w1;
    if (pit_width == 5) {
      x3 = 1 + randn(2);
      w1 = 1 + randn(2);
    } else if (pit_width == 6) {
      x3 = 2 + randn(2);
      w1 = 1 + randn(2);
    } else {
      x3 = 2 + randn(2);
      const int x4 = 2 + randn(2);
      w1 = pit_width - x3 - x4;
    }
    ground(curr_x + x1 + x3, curr_y - 1, w1, 1);
  }
}

void Builder::flat_section(int curr_x, int curr_y, int dx, bool allow_monsters) {
  const int dif = level_.difficulty;
  ground(curr_x, 0, dx, curr_y);
  int ob1_x = -1, ob2_x = -1;
  if (randn(10) < 2 * dif && dx > 3) {
    ob1_x = curr_x + randn(dx - 2) + 1;
    saw(ob1_x, curr_y);
  }
  // procgen draws randn(10) before testing the mode, so easy and hard share the stream here.
  if (randn(10) < dif && dx > 3 && kMaxDx >= 4 && allow_monsters) {
    ob2_x = curr_x + randn(dx - 2) + 1;
    enemy(ob2_x, curr_y);
  }
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int crate_x = curr_x + randn(dx - 2) + 1;
    if (randn(2) == 1 && ob1_x != crate_x && ob2_x != crate_x) {
      const int pile_height = randn(3) + 1;
      for (int j = 0; j < pile_height; ++j) crate(crate_x, curr_y + j);
    }
  }
}

void Builder::generate() {
  // Themes first, as procgen's game_reset does; easy mode keeps one fixed theme.
  const int background = randn(kNumBackgrounds);
  if (level_.mode == DistributionMode::Hard) {
    level_.theme.background = background;
    level_.theme.agent = randn(kNumAgentThemes);
    level_.theme.wall = randn(kNumWallThemes);
  }

  frame();

  // generate_coin_to_the_right
  const int dif = randn(3) + 1;
  level_.difficulty = dif;
  const int num_sections = randn(dif) + dif;
  int curr_x = 5;
  int curr_y = 1;
  level_.danger = randn(3);
  const bool allow_monsters = level_.mode != DistributionMode::Easy;

  for (int section = 0; section < num_sections; ++section) {
    if (curr_x + 15 >= kWorldWidth) break;
    ++level_.num_sections;
    int dy = randn(4) + 1 + dif / 3;
    if (dy > kMaxDy) dy = kMaxDy;
    if (curr_y >= 20)
      dy = -dy;
    else if (curr_y >= 5 && randn(2) == 1)
      dy = -dy;
    const int dx = randn(2 * dif) + 3 + dif / 3;
    curr_y += dy;
    if (curr_y < 1) curr_y = 1;

    const bool use_pit = dx > 7 && curr_y > 3 && randn(20) >= dif;
    if (use_pit)
      pit_section(curr_x, curr_y, dx);
    else
      flat_section(curr_x, curr_y, dx, allow_monsters);

    if (!is_wall(level_.tile(curr_x - 1, curr_y))) set(curr_x - 1, curr_y, Tile::EnemyBarrier);
    curr_x += dx;
    set(curr_x, curr_y, Tile::EnemyBarrier);
  }

  set(curr_x, curr_y, Tile::Coin);
  level_.coin = {curr_x, curr_y};
  ground(curr_x, 0, 1, curr_y);
  fill(curr_x + 1, 0, kWorldWidth - curr_x - 1, kWorldHeight, Tile::WallMid);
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
