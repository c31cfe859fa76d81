#include "envs/coinrun/coinrun2018_level.h"

#include "envs/coinrun/coinrun2018_sim.h"
#include "envs/coinrun/coinrun_layout.h"

namespace ilpo::envs::coinrun {

namespace {

/// What a cell of the 2018 game's character grid holds while the level is built: saws and
/// walkers are cells until the last pass turns them into monsters, so that a later write (a
/// walker over a saw) replaces an earlier one as in the original.
enum class Cell2018 : uint8_t {
  Space,
  WallTop,
  WallMid,
  LavaTop,
  LavaMid,
  Coin,
  Saw,
  Walker,
  Crate
};

/// The level's tile for a finished grid cell: crates become objects on space; saws and walkers
/// are monsters by then.
Tile tile_of(Cell2018 c) {
  constexpr Tile kTiles[] = {Tile::Space,   Tile::WallTop, Tile::WallMid,
                             Tile::LavaTop, Tile::LavaMid, Tile::Coin,
                             Tile::Space,   Tile::Space,   Tile::Space};
  return kTiles[static_cast<int>(c)];
}

bool is_wall_cell(Cell2018 c) {
  return c == Cell2018::WallTop || c == Cell2018::WallMid;
}

class Builder2018 {
 public:
  explicit Builder2018(uint32_t seed) : grid_(seed, cells_) { cells_.fill(Cell2018::Space); }

  // The Painter of coinrun_layout.h.
  int randn(int n) { return grid_.randn(n); }
  void ground(int x, int y, int dx, int dy) {
    grid_.fill_block_top(x, y, dx, dy, Cell2018::WallMid, Cell2018::WallTop);
  }
  void pit_hazard(int danger, int x, int width, int lava_height) {
    if (danger == 0)
      grid_.fill_block_top(x, 1, width, lava_height, Cell2018::LavaMid, Cell2018::LavaTop);
    else
      grid_.fill(x, 1, width, 1, danger == 1 ? Cell2018::Saw : Cell2018::Walker);
  }
  void saw(int x, int y) { grid_.set(x, y, Cell2018::Saw); }
  bool flat_enemies() const { return true; }
  void enemy(int x, int y) { grid_.set(x, y, Cell2018::Walker); }
  int crate_span(int dx) const { return dx - 1; }
  void crate(int x, int y) {
    randn(4);  // the crate's sprite
    grid_.set(x, y, Cell2018::Crate);
  }
  void section_done(int, int, int) {}

  Level build(uint32_t seed, bool high_difficulty);

 private:
  void add_monsters(Level& level);

  GridPainter<Cell2018>::Grid cells_{};
  GridPainter<Cell2018> grid_;
};

/// The 2018 game's last pass, row by row from y = 1 and left to right: a wall under a wall
/// becomes a mid-wall; each saw or walker cell draws its sprite theme and becomes a monster.
void Builder2018::add_monsters(Level& level) {
  for (int y = 1; y < kWorldHeight; ++y)
    for (int x = 1; x < kWorldWidth - 1; ++x) {
      const Cell2018 c = grid_.get(x, y);
      const bool wall_beside =
          is_wall_cell(grid_.get(x - 1, y)) || is_wall_cell(grid_.get(x + 1, y));
      if (is_wall_cell(c) && is_wall_cell(grid_.get(x, y - 1)))
        grid_.set(x, y - 1, Cell2018::WallMid);
      if (c != Cell2018::Saw && c != Cell2018::Walker) continue;
      const int theme = randn(c == Cell2018::Saw ? 1 : kNum2018WalkerThemes);
      grid_.set(x, y, Cell2018::Space);
      if (c == Cell2018::Saw) {
        level.add_saw(x, y);
      } else if (!wall_beside) {  // a walker needs room to walk
        level.add_enemy(static_cast<float>(x), static_cast<float>(y), rules2018::kMonsterStartVx);
        level.enemies.back().theme = theme;
      }
    }
}

Level Builder2018::build(uint32_t seed, bool high_difficulty) {
  Level level;
  level.seed = seed;
  level.rules = Rules::CoinRun2018;
  level.high_difficulty = high_difficulty;
  level.tiles.fill(Tile::Space);
  level.objects.fill(0);

  grid_.frame(Cell2018::WallTop, Cell2018::WallMid);
  level.difficulty = high_difficulty ? 3 : randn(3) + 1;
  const Cell coin = walk_sections(*this, level);
  grid_.set(coin.x, coin.y, Cell2018::Coin);
  ground(coin.x, 0, 1, coin.y);
  grid_.fill(coin.x + 1, 0, 1, kWorldHeight, Cell2018::WallMid);
  level.coin = coin;
  add_monsters(level);

  level.theme.agent = randn(kNumAgentThemes);
  level.theme.wall = randn(kNumWallThemes);
  level.theme.background = randn(kNum2018Backgrounds) % kNumBackgrounds;

  for (int y = 0; y < kWorldHeight; ++y)
    for (int x = 0; x < kWorldWidth; ++x) {
      const Cell2018 c = grid_.get(x, y);
      level.set_tile(x, y, tile_of(c));
      if (c == Cell2018::Crate) level.add_crate(x, y);
    }
  return level;
}

}  // namespace

Level generate_level_2018(uint32_t seed, bool high_difficulty) {
  return Builder2018(seed).build(seed, high_difficulty);
}

}  // namespace ilpo::envs::coinrun
