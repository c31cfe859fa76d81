#pragma once
/// CoinRun level generation: a pure function from a level seed to an immutable level. Two games'
/// rules (`Rules`): procgen's, here, and the original 2018 game's (coinrun2018_level.h); both walk
/// the sections of coinrun_layout.h.
///
/// Follows procgen's `generate_coin_to_the_right` (openai/procgen src/games/coinrun.cpp) as
/// summarised from procgen's src/games/coinrun.cpp: a 64x64 tile grid framed by walls, a run of
/// ground sections rising and falling by at most kMaxDy, pits at most kMaxDx wide holding lava,
/// saws or enemies, saws, walking enemies and one-way crate stacks on flat ground, and the coin at
/// the end. randn(n) is `std::mt19937() % n` on a generator seeded with the level seed, drawn in
/// procgen's order. Levels are not bit-identical to procgen's, whose stream also holds draws
/// that depend on its art assets (backgrounds, crate and enemy sprite themes).

#include <array>
#include <cstdint>
#include <vector>

namespace ilpo::envs::coinrun {

/// What fills one grid cell. Crates and saws are entities in procgen; they sit exactly on cells
/// and never move, so they are kept as cell flags here (see Level::objects).
enum class Tile : uint8_t {
  Space,
  WallMid,       ///< ground body; blocks the agent
  WallTop,       ///< ground surface; blocks the agent
  LavaMid,       ///< kills on touch
  LavaTop,       ///< kills on touch
  EnemyBarrier,  ///< invisible; turns enemies around, the agent passes
  Coin,          ///< reward 10 and the end of the episode on touch
};

enum class DistributionMode { Easy, Hard };

/// Which game a level, and the steps on it, follow.
enum class Rules : uint8_t {
  Procgen,      ///< procgen's CoinRun (the default; its modes are DistributionMode)
  CoinRun2018,  ///< OpenAI's original CoinRun of 2018, the ILPO paper's (coinrun2018_*.h)
};

/// One stretch of ground the generator built (for describing levels; nothing steps on it).
struct Section {
  int x = 0, width = 0;  ///< columns [x, x + width)
  int height = 0;        ///< rows below it are ground: the agent stands at y = height
  bool pit = false;
  int pit_x = 0, pit_width = 0;      ///< the pit's columns
  int stone_x = 0, stone_width = 0;  ///< a stepping stone in a pit wider than 4 (width 0: none)
  int lava_height = 0;               ///< rows of lava in the pit, when it holds lava
};

/// A walking enemy's starting position and velocity: under procgen rules its centre (half-size
/// kEntityRadius), under coinrun2018 rules its lower-left corner (a unit box).
struct EnemySpawn {
  float x = 0, y = 0, vx = 0;
  int theme = 0;  ///< colour index, for rendering only
};

struct Cell {
  int x = 0, y = 0;
};

/// Colour choices of a level (hard mode draws them; easy mode fixes them to 0).
struct LevelTheme {
  int background = 0;  ///< < kNumBackgrounds
  int wall = 0;        ///< < kNumWallThemes
  int agent = 0;       ///< < kNumAgentThemes
};

constexpr int kWorldWidth = 64;  ///< coinrun.md: a 64x64 tile grid
constexpr int kWorldHeight = 64;
constexpr int kMaxDy = 5;  ///< coinrun.md: int(max_jump^2 / (2 gravity) - 0.5)
constexpr int kMaxDx = 7;  ///< coinrun.md: int(maxspeed * 2 max_jump / gravity - 0.5)
constexpr int kNumBackgrounds = 6;
constexpr int kNumWallThemes = 6;   ///< procgen: Dirt, Grass, Planet, Sand, Snow, Stone
constexpr int kNumAgentThemes = 5;  ///< procgen: Beige, Blue, Green, Pink, Yellow
constexpr int kNumEnemyThemes = 9;  ///< procgen: nine walking-enemy sprites
constexpr int kMaxEnemies = 48;     ///< at most 5 sections of 7 pit enemies, plus flat ones

/// Bits of Level::objects.
constexpr uint8_t kCrateBit = 1;
constexpr uint8_t kSawBit = 2;

/// One generated level. Immutable once generated; shared between env clones.
struct Level {
  uint32_t seed = 0;
  Rules rules = Rules::Procgen;
  DistributionMode mode = DistributionMode::Easy;  ///< procgen rules only
  bool high_difficulty = false;                    ///< coinrun2018 rules: difficulty fixed at 3
  int difficulty = 1;                              ///< procgen's dif, 1..3
  int num_sections = 0;                            ///< sections actually built
  int danger = 0;                                  ///< pit danger: 0 lava, 1 saws, 2 enemies
  std::vector<Section> sections;
  std::array<Tile, kWorldWidth * kWorldHeight> tiles{};       ///< index y * kWorldWidth + x, y up
  std::array<uint8_t, kWorldWidth * kWorldHeight> objects{};  ///< kCrateBit | kSawBit per cell
  std::vector<Cell> crates;  ///< cells holding a crate (no duplicates)
  std::vector<Cell> saws;
  std::vector<EnemySpawn> enemies;
  Cell coin;
  LevelTheme theme;

  /// The tile at integer cell (x, y); outside the grid reads as WallMid (procgen's
  /// out_of_bounds_object).
  Tile tile(int x, int y) const {
    if (x < 0 || y < 0 || x >= kWorldWidth || y >= kWorldHeight) return Tile::WallMid;
    return tiles[y * kWorldWidth + x];
  }
  /// The tile under world point (x, y) (procgen's get_obj_from_floats).
  Tile tile_at(float x, float y) const {
    if (x < 0 || y < 0) return Tile::WallMid;
    return tile(static_cast<int>(x), static_cast<int>(y));
  }
  uint8_t object(int x, int y) const {
    if (x < 0 || y < 0 || x >= kWorldWidth || y >= kWorldHeight) return 0;
    return objects[y * kWorldWidth + x];
  }

  // Editing, for hand-made levels (tests, tools); cells must lie inside the grid.
  void set_tile(int x, int y, Tile t) { tiles[y * kWorldWidth + x] = t; }
  void add_crate(int x, int y);
  void add_saw(int x, int y);
  void add_enemy(float x, float y, float vx);
};

inline bool is_wall(Tile t) {
  return t == Tile::WallMid || t == Tile::WallTop;
}
inline bool is_lava(Tile t) {
  return t == Tile::LavaMid || t == Tile::LavaTop;
}

/// Generates the level for `seed`; the same seed and mode always give the same level.
Level generate_level(uint32_t seed, DistributionMode mode);

/// A level with only the frame walls and the floor (top at y = 1), the coin at (62, 1), for
/// hand-made test levels.
Level empty_level();

}  // namespace ilpo::envs::coinrun
