#pragma once
/// CoinRun simulation: the dynamic state of one episode and the step function, separate from
/// level generation and rendering. step(), initial_state() and has_support() follow the level's
/// rules: procgen's here, the 2018 game's in coinrun2018_sim.cpp.
///
/// Physics from procgen's src/games/coinrun.cpp (and
/// src/basic-abstract-game.cpp): velocity mixing with `mixrate` (scaled by `air_control` in the
/// air), jumps only from support, gravity, movement in sub-steps that snap to tile edges, crates
/// as one-way platforms, enemies that walk and turn at walls and barriers. Arithmetic is float32,
/// as procgen's. Choices where the summary is silent:
///  - procgen breaks exact |vx| == |vy| ties in the sub-step order with a random draw; here x
///    goes first (ties are practically only vx == vy == 0, where the order does not matter);
///  - the landing on a crate is placed exactly on the crate's top, and the "came from above"
///    test uses the same expression, so an agent resting on a crate never slips through it;
///  - enemies ignore crates (in procgen their vertical zero sub-step can mark the agent as
///    standing on a crate, a bug not reproduced).
///
/// The state is a small value type: copying it is a snapshot, assigning it back a restore.

#include <array>
#include <cstdint>

#include "envs/coinrun/coinrun_level.h"

namespace ilpo::envs::coinrun {

// Constants of coinrun.md ("World and physics"), procgen's CoinRun::game_reset.
constexpr float kGravity = 0.2f;
constexpr float kMaxJump = 1.5f;  ///< jump take-off speed, and the |vy| clip
constexpr float kAirControl = 0.15f;
constexpr float kMaxSpeed = 0.5f;  ///< horizontal speed limit, tiles per step
constexpr float kMixRate = 0.2f;
constexpr float kAgentRx = 0.5f;  ///< agent half-extents
constexpr float kAgentRy = 0.5787f;
constexpr float kEntityRadius = 0.5f;  ///< saws, crates and enemies fill one cell
constexpr float kEnemySpeed = 0.15f;
constexpr float kSupportProbe = 0.01f;  ///< support probes sit this far inside and below
constexpr float kCornerMargin = 0.98f;  ///< procgen's sub_step margin on the corner probes
constexpr float kPosEps = -0.001f;      ///< procgen's POS_EPS: grid and crate overlap margin
constexpr float kCoinReward = 10.0f;

/// procgen's move codes: vx = move / 3 - 1, vy = move % 3 - 1.
namespace move {
constexpr int kDownLeft = 0, kLeft = 1, kJumpLeft = 2, kDown = 3, kNone = 4, kJump = 5,
              kDownRight = 6, kRight = 7, kJumpRight = 8;
}  // namespace move

struct EnemyState {
  float x = 0, vx = 0;  ///< y never changes (Level::enemies[i].y)
};

enum class EndCause : uint8_t { None, Coin, Lava, Saw, Enemy, OutOfWorld };

/// Everything that changes during an episode (the level itself is immutable).
struct State {
  /// Agent position and velocity, tiles (per step), y up: the centre under procgen rules, the
  /// lower-left corner of its unit box under coinrun2018 rules.
  float x = 0, y = 0, vx = 0, vy = 0;
  float last_y = 0;          ///< agent y before the last step (crate landings)
  bool on_crate = false;     ///< the last step ended standing on a crate
  bool supported = false;    ///< the agent had support at the start of the last step
  bool facing_right = true;  ///< for rendering
  int32_t time = 0;          ///< steps taken
  int32_t num_enemies = 0;
  std::array<EnemyState, kMaxEnemies> enemies{};
  // coinrun2018 rules only (they stay at their defaults under procgen's):
  float spring = 0;                   ///< the jump charged while jump is held on support
  bool coin_taken = false;            ///< the coin was touched (it is gone from the level)
  EndCause pending = EndCause::None;  ///< the game ended in a step and reports it in the next
};

bool operator==(const State& a, const State& b);
inline bool operator!=(const State& a, const State& b) {
  return !(a == b);
}

struct StepOutcome {
  float reward = 0;
  bool done = false;
  EndCause cause = EndCause::None;
  /// coinrun2018 rules: this step ended the game (the coin, lava), which the 2018 game reports
  /// only in the next step's `done`; `cause` says why. Never set under procgen rules.
  bool late_end = false;
};

/// The state at the start of an episode on `level`: the agent at (1 + rx, 1 + ry), at rest
/// (coinrun2018: at (1, 1)).
State initial_state(const Level& level);

/// Advances `state` one step under procgen move code `move_code` (0..8).
StepOutcome step(const Level& level, State& state, int move_code);

/// Whether the agent stands on something it could jump from (the support test of coinrun.md,
/// evaluated on the current state; coinrun2018: whether the last step ended on support).
bool has_support(const Level& level, const State& state);

}  // namespace ilpo::envs::coinrun
