// CoinRun physics on hand-made levels: gravity, landing, walls, the jump, crates, hazards,
// enemies (constants and rules of procgen's src/games/coinrun.cpp).
#include <catch2/catch.hpp>

#include "envs/coinrun/coinrun_sim.h"

using namespace ilpo::envs::coinrun;

namespace {

State agent_at(const Level& level, float x, float y) {
  State s = initial_state(level);
  s.x = x;
  s.y = y;
  s.last_y = y;
  return s;
}

StepOutcome repeat(const Level& level, State& s, int move_code, int steps) {
  StepOutcome out;
  for (int i = 0; i < steps && !out.done; ++i) out = step(level, s, move_code);
  return out;
}

constexpr float kGroundY = 1 + kAgentRy;  // standing on the floor of empty_level()

}  // namespace

TEST_CASE("the agent falls under gravity and lands on the ground", "[envs][coinrun][physics]") {
  const Level level = empty_level();
  State s = agent_at(level, 10.5f, 10.0f);
  step(level, s, move::kNone);
  CHECK(s.vy == Approx(-kGravity));
  CHECK(s.y == Approx(10.0f - kGravity));
  step(level, s, move::kNone);
  CHECK(s.vy == Approx(-2 * kGravity));
  CHECK(s.y == Approx(10.0f - 3 * kGravity));
  repeat(level, s, move::kNone, 40);
  CHECK(s.y == Approx(kGroundY).margin(1e-5));
  CHECK(s.vy == 0.0f);
  CHECK(has_support(level, s));
  // Resting stays put.
  const float rest = s.y;
  repeat(level, s, move::kNone, 10);
  CHECK(s.y == rest);
  CHECK(s.x == 10.5f);
}

TEST_CASE("falling speed is clipped at max_jump", "[envs][coinrun][physics]") {
  const Level level = empty_level();
  State s = agent_at(level, 10.5f, 50.0f);
  repeat(level, s, move::kNone, 12);
  CHECK(s.vy == Approx(-kMaxJump));
}

TEST_CASE("the agent cannot pass walls", "[envs][coinrun][physics]") {
  Level level = empty_level();
  for (int y = 1; y < 6; ++y) level.set_tile(20, y, Tile::WallMid);
  State s = agent_at(level, 15.5f, kGroundY);
  repeat(level, s, move::kRight, 100);
  CHECK(s.x == Approx(20 - kAgentRx));
  CHECK(s.vx == Approx(0).margin(0.2f));
  // And from the other side, and against the world's own frame.
  s = agent_at(level, 25.5f, kGroundY);
  repeat(level, s, move::kLeft, 100);
  CHECK(s.x == Approx(21 + kAgentRx));
  s = agent_at(level, 5.5f, kGroundY);
  repeat(level, s, move::kLeft, 100);
  CHECK(s.x == Approx(1 + kAgentRx));
  // A ceiling stops a jump.
  for (int x = 30; x < 33; ++x) level.set_tile(x, 4, Tile::WallMid);
  s = agent_at(level, 31.5f, kGroundY);
  step(level, s, move::kJump);
  repeat(level, s, move::kNone, 3);
  CHECK(s.y + kAgentRy <= 4.0f + 1e-5f);
}

TEST_CASE("horizontal speed mixes towards maxspeed, slower in the air",
          "[envs][coinrun][physics]") {
  const Level level = empty_level();
  State s = agent_at(level, 5.5f, kGroundY);
  step(level, s, move::kRight);
  CHECK(s.vx == Approx(kMixRate * kMaxSpeed));
  repeat(level, s, move::kRight, 40);
  CHECK(s.vx == Approx(kMaxSpeed).epsilon(1e-3));
  // In the air the mixing rate is scaled by air_control.
  State air = agent_at(level, 5.5f, 40.0f);
  step(level, air, move::kRight);
  CHECK(air.vx == Approx(kMixRate * kAirControl * kMaxSpeed));
  // Letting go on the ground: speeds below mix * maxspeed snap to 0.
  repeat(level, s, move::kNone, 5);
  CHECK(s.vx > 0.0f);
  repeat(level, s, move::kNone, 10);
  CHECK(s.vx == 0.0f);
}

TEST_CASE("jump height and air time follow max_jump and gravity", "[envs][coinrun][physics]") {
  const Level level = empty_level();
  State s = agent_at(level, 10.5f, kGroundY);
  step(level, s, move::kNone);  // settle: vy back to 0 with support
  REQUIRE(has_support(level, s));
  // Take-off moves by max_jump (no gravity that step), then vy drops by gravity each step.
  double expected_peak = 0;
  for (float v = kMaxJump; v > 0; v -= kGravity) expected_peak += v;
  step(level, s, move::kJump);
  CHECK(s.y - kGroundY == Approx(kMaxJump));
  float peak = s.y;
  int air_steps = 1;
  while (s.y > kGroundY + 1e-4f && air_steps < 100) {
    step(level, s, move::kJump);  // holding jump in the air does nothing
    peak = std::max(peak, s.y);
    ++air_steps;
  }
  CHECK(peak - kGroundY == Approx(expected_peak).margin(1e-4));
  CHECK(expected_peak == Approx(6.4).margin(1e-4));
  CHECK(air_steps == Approx(2 * kMaxJump / kGravity).margin(2));
  // A jump from the air is ignored.
  State air = agent_at(level, 10.5f, 20.0f);
  step(level, air, move::kJump);
  CHECK(air.vy == Approx(-kGravity));
}

TEST_CASE("crates are one-way platforms", "[envs][coinrun][physics]") {
  Level level = empty_level();
  level.add_crate(10, 4);  // floating, top at y = 5
  SECTION("falling onto a crate lands on it") {
    State s = agent_at(level, 10.5f, 9.0f);
    repeat(level, s, move::kNone, 30);
    CHECK(s.y == 5 + kAgentRy);
    CHECK(s.vy == 0.0f);
    CHECK(has_support(level, s));
    repeat(level, s, move::kNone, 30);
    CHECK(s.y == 5 + kAgentRy);
    step(level, s, move::kJump);  // and one can jump from it
    CHECK(s.vy > 0.0f);
  }
  SECTION("jumping up from below passes through and lands on top") {
    State s = agent_at(level, 10.5f, kGroundY);
    step(level, s, move::kNone);
    step(level, s, move::kJump);
    repeat(level, s, move::kNone, 30);
    CHECK(s.y == 5 + kAgentRy);
  }
  SECTION("pressing down drops through") {
    State s = agent_at(level, 10.5f, 5 + kAgentRy);
    repeat(level, s, move::kNone, 3);
    REQUIRE(s.y == 5 + kAgentRy);
    repeat(level, s, move::kDown, 30);
    CHECK(s.y == Approx(kGroundY).margin(1e-5));
  }
  SECTION("crates never block sideways") {
    Level low = empty_level();
    low.add_crate(12, 1);  // on the floor
    State s = agent_at(low, 9.5f, kGroundY);
    repeat(low, s, move::kRight, 30);
    CHECK(s.x > 14.0f);
    CHECK(s.y == Approx(kGroundY).margin(1e-5));
  }
}

TEST_CASE("lava, saws and enemies end the episode, and the coin pays 10",
          "[envs][coinrun][physics]") {
  Level level = empty_level();
  SECTION("lava") {
    level.set_tile(8, 1, Tile::LavaTop);
    State s = agent_at(level, 8.5f, 4.0f);
    const StepOutcome out = repeat(level, s, move::kNone, 30);
    CHECK(out.done);
    CHECK(out.cause == EndCause::Lava);
    CHECK(out.reward == 0.0f);
  }
  SECTION("saw") {
    level.add_saw(8, 1);
    State s = agent_at(level, 5.5f, kGroundY);
    const StepOutcome out = repeat(level, s, move::kRight, 30);
    CHECK(out.cause == EndCause::Saw);
    CHECK(s.x < 8.0f);
  }
  SECTION("enemy") {
    level.add_enemy(12.5f, 1.5f, -kEnemySpeed);
    State s = agent_at(level, 5.5f, kGroundY);
    const StepOutcome out = repeat(level, s, move::kNone, 60);
    CHECK(out.cause == EndCause::Enemy);
  }
  SECTION("coin") {
    State s = agent_at(level, 55.5f, kGroundY);
    const StepOutcome out = repeat(level, s, move::kRight, 60);
    CHECK(out.done);
    CHECK(out.cause == EndCause::Coin);
    CHECK(out.reward == kCoinReward);
  }
}

TEST_CASE("enemies walk at 0.15 per step and turn at walls and barriers",
          "[envs][coinrun][physics]") {
  Level level = empty_level();
  level.set_tile(20, 1, Tile::EnemyBarrier);
  level.set_tile(10, 1, Tile::WallMid);
  level.add_enemy(15.5f, 1.5f, kEnemySpeed);
  State s = initial_state(level);
  step(level, s, move::kNone);
  CHECK(s.enemies[0].x == Approx(15.5f + kEnemySpeed));
  float lo = 100, hi = -100;
  for (int t = 0; t < 400; ++t) {
    step(level, s, move::kNone);
    lo = std::min(lo, s.enemies[0].x);
    hi = std::max(hi, s.enemies[0].x);
  }
  // The corner probes sit 0.98 r out, so an enemy may overlap a wall by up to 0.01.
  CHECK(hi <= 20 - kEntityRadius * kCornerMargin);
  CHECK(hi > 19.3f);
  CHECK(lo >= 11 + kEntityRadius * kCornerMargin);
  CHECK(lo < 11.7f);
  CHECK(std::fabs(s.enemies[0].vx) == Approx(kEnemySpeed));
}

TEST_CASE("the state copies as a snapshot", "[envs][coinrun][physics]") {
  Level level = empty_level();
  level.add_enemy(15.5f, 1.5f, kEnemySpeed);
  State s = initial_state(level);
  repeat(level, s, move::kJumpRight, 7);
  const State snapshot = s;
  repeat(level, s, move::kRight, 9);
  State again = snapshot;
  repeat(level, again, move::kRight, 9);
  CHECK(again == s);
  CHECK(snapshot != s);
}
