#pragma once
/// CoinRun rendering: flat colours and simple shapes drawn with OpenCV into a uint8 RGB buffer.
///
/// The camera follows the agent and shows 13 tiles across (procgen's `visibility`), so one tile
/// is resolution / 13 pixels. The static part of a level (ground, lava, crates, saws, the coin)
/// is drawn once per level into a cached image at the target resolution; a frame copies the
/// camera's window out of it and draws the moving parts (enemies, the agent) and, when asked,
/// procgen's velocity block: two squares 0.2 H on a side in the top-left corner, grey levels
/// 0.5 vx / maxspeed + 0.5 and 0.5 vy / max_jump + 0.5. No art is copied from procgen.
///
/// Under coinrun2018 rules the geometry is the 2018 game's (its paint_the_world at zoom 5):
/// 5 pixels a tile at 64 x 64 (12.8 tiles across), the camera putting the centre of the agent's
/// unit box at pixel (W/2 - 1, H/2 + 1) (Qt's QRect::center of the frame, and the row flip), the
/// agent a unit box with its head in the tile above (the 2018 sprite is 1 x 2 tiles standing on
/// the box's bottom), walkers and saws unit boxes at their corners, and the coin gone once taken.
/// The art stays the project's own flat colours, but the agent takes the 2018 game's five poses
/// (its Agent::picture): in the air, crouched while a jump charges or down is held, standing, and
/// two walking strides that alternate every 5 steps. The crouch is the only visible sign of a
/// charging jump, so without it "hold jump" and "do nothing" give the same next frame.

#include <cstdint>
#include <vector>

#include "envs/coinrun/coinrun_level.h"
#include "envs/coinrun/coinrun_sim.h"

namespace ilpo::envs::coinrun {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};
inline bool operator==(Rgb a, Rgb b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}
inline bool operator!=(Rgb a, Rgb b) {
  return !(a == b);
}

/// The colours one level is drawn with (from its LevelTheme).
struct Palette {
  Rgb background, wall, wall_top, lava, lava_top, crate, crate_edge, saw, saw_hub, coin, coin_edge,
      agent, agent_eye;
  Rgb enemies[kNumEnemyThemes];
};

Palette palette_for(const LevelTheme& theme);

/// The 2018 game's agent sprites, chosen from the state after a step as its Agent::picture does
/// (ladders, which the "standard" game has none of, aside).
enum class Pose2018 : uint8_t { Stand, Walk1, Walk2, Jump, Duck };

/// In the air (vy != 0) -> Jump; else a spring charged or down held (spring != 0) -> Duck; else
/// at rest (vx == 0) -> Stand; else Walk1 for steps 0-4, 10-14, ... and Walk2 between.
Pose2018 pose_2018(const State& state);

class Renderer {
 public:
  /// Tiles visible across the frame (procgen's CoinRun visibility).
  static constexpr float kVisibleTiles = 13.0f;
  /// coinrun2018: the maze's 64 rows over the 2018 game's default zoom of 5.
  static constexpr float kVisibleTiles2018 = 64.0f / 5.0f;

  /// Draws the static part of `level` at `resolution` x `resolution`.
  Renderer(const Level& level, int resolution);

  int resolution() const { return resolution_; }
  uint32_t level_seed() const { return level_seed_; }
  DistributionMode mode() const { return mode_; }

  /// Draws the frame of `state` into `rgb` (resolution * resolution * 3 bytes, row-major RGB).
  void render(const Level& level, const State& state, bool paint_velocity, uint8_t* rgb) const;

 private:
  int px_x(float world_x) const;  ///< cache column of world x
  int px_y(float world_y) const;  ///< cache row of world y (y grows downwards in pixels)

  int resolution_;
  uint32_t level_seed_;
  Rules rules_;
  DistributionMode mode_;
  float unit_;  ///< pixels per tile
  Palette palette_;
  int cache_top_ = 0;  ///< world y of the cache's top edge
  int cache_w_ = 0, cache_h_ = 0;
  std::vector<uint8_t> cache_;  ///< cache_h_ x cache_w_ x 3, the static level with a wall margin
};

}  // namespace ilpo::envs::coinrun
