#include "envs/coinrun/coinrun2018_sim.h"

#include <cmath>

namespace ilpo::envs::coinrun::rules2018 {

namespace {

float clip_abs(float v, float limit) {
  if (v > limit) return limit;
  if (v < -limit) return -limit;
  return v;
}

float sign_of(float v) {
  return v > 0 ? 1.0f : (v == 0 ? 0.0f : -1.0f);
}

/// The cell under a point, as the 2018 game indexes its grid: coordinates truncated to int.
Tile cell(const Level& level, double x, double y) {
  return level.tile(static_cast<int>(x), static_cast<int>(y));
}

bool wall_at(const Level& level, int x, int y) {
  return is_wall(level.tile(x, y));
}

/// The row under y, sampled at x + .1 and x + .9 (in double, as the 2018 game adds double
/// literals to its float position): free of walls, and of crates when `crates_count`.
bool has_vertical_space(const Level& level, float x, float y, bool crates_count) {
  for (const double px : {static_cast<double>(x) + .1, static_cast<double>(x) + .9}) {
    if (is_wall(cell(level, px, y))) return false;
    if (crates_count && (level.object(static_cast<int>(px), static_cast<int>(y)) & kCrateBit))
      return false;
  }
  return true;
}

/// What one step of the agent's move saw and decided.
struct Move {
  int dx = 0, dy = 0;
  bool support = false;
  float reward = 0;
};

/// Touching a cell: lava ends the game, the coin pays 10 and ends it (and disappears).
void touch(const Level& level, State& s, int x, int y, Move& m) {
  const Tile t = level.tile(x, y);
  if (is_lava(t) && s.pending == EndCause::None) s.pending = EndCause::Lava;
  if (t == Tile::Coin && !s.coin_taken) {
    s.coin_taken = true;
    m.reward += kCoinReward;
    s.pending = EndCause::Coin;
  }
}

void sub_step(const Level& level, State& s, float step_x, float step_y, Move& m) {
  const float ny = s.y + step_y;
  const float nx = s.x + step_x;
  if (step_y < 0 && !has_vertical_space(level, s.x, ny, false)) {
    s.y = static_cast<float>(static_cast<int>(ny) + 1);
    m.support = true;
    s.vy = 0;
  } else if (step_y < 0 && !has_vertical_space(level, s.x, ny, true)) {
    // A crate holds the agent only when it enters the crate's row from above and down is not
    // held.
    if (m.dy >= 0 && static_cast<int>(ny) != static_cast<int>(s.y)) {
      s.y = static_cast<float>(static_cast<int>(ny) + 1);
      s.vy = 0;
      m.support = true;
    } else {
      m.support = false;
      s.y = ny;
    }
  } else if (step_y > 0 && !has_vertical_space(level, s.x, ny + 1, false)) {
    s.y = static_cast<float>(static_cast<int>(ny));
    while (!has_vertical_space(level, s.x, s.y, false)) s.y -= 1;
    s.vy = 0;
  } else {
    s.y = ny;
  }

  // Horizontal blocking looks at the box's bottom row only; the touched cells are those at the
  // old column and the new row.
  const int ix = static_cast<int>(s.x);
  const int iy = static_cast<int>(s.y);
  const int inx = static_cast<int>(nx);
  if (step_x < 0 && wall_at(level, inx, iy)) {
    s.vx = 0;
    s.x = static_cast<float>(inx + 1);
  } else if (step_x > 0 && wall_at(level, inx + 1, iy)) {
    s.vx = 0;
    s.x = static_cast<float>(inx);
  } else {
    s.x = nx;
  }
  touch(level, s, ix, iy, m);
  touch(level, s, ix, iy + 1, m);
  touch(level, s, ix + 1, iy, m);
  touch(level, s, ix + 1, iy + 1, m);
}

void move_agent(const Level& level, State& s, Move& m) {
  if (s.spring > 0 && s.vy == 0 && m.dy == 0) {  // the charged jump fires
    s.vy = kMaxJump;
    s.spring = 0;
    m.support = true;
  } else {
    s.vy -= kGravity;
  }
  s.vy = clip_abs(s.vy, kMaxJump);
  s.vx = clip_abs(s.vx, kMaxSpeed);

  const float pct = 1.0f / kSubSteps;
  for (int k = 0; k < kSubSteps; ++k) {
    sub_step(level, s, s.vx * pct, s.vy * pct, m);
    if (s.vx == 0 && s.vy == 0) break;
  }

  if (m.support) {
    // The spring adds in double, as the 2018 game's sign() returns one; max_jump / 4 is exact.
    if (m.dy > 0) s.spring = static_cast<float>(double{s.spring} + double{kMaxJump} / 4);
    if (m.dy < 0) s.spring = kDownSpring;
    if (m.dy == 0 && s.spring < 0) s.spring = 0;
    s.spring = clip_abs(s.spring, kMaxJump);
    s.vx = (1 - kMixRate) * s.vx;
    if (s.spring == 0) s.vx += kMixRate * kMaxSpeed * static_cast<float>(m.dx);
    if (std::fabs(s.vx) < kMixRate * kMaxSpeed) s.vx = 0;
  } else {
    s.spring = 0;
    const float air = kAirControl * kMixRate;  // 0.03: the push is not scaled by max_speed
    s.vx = (1 - air) * s.vx + air * static_cast<float>(m.dx);
  }
  if (s.vx < 0) s.facing_right = false;
  if (s.vx > 0) s.facing_right = true;
}

/// A walker eases towards +-kEnemySpeed, turning away from a wall beside it or an edge below it.
void move_walker(const Level& level, float y, EnemyState& e) {
  float control = sign_of(e.vx);
  const int ix = static_cast<int>(e.x);
  const int iy = static_cast<int>(y);
  if (wall_at(level, ix, iy)) control = +1;
  if (wall_at(level, ix + 1, iy)) control = -1;
  if (!wall_at(level, ix, iy - 1)) control = +1;
  if (!wall_at(level, ix + 1, iy - 1)) control = -1;
  e.vx = clip_abs(kMonsterMixRate * control + (1 - kMonsterMixRate) * e.vx, kEnemySpeed);
  e.x += e.vx;
}

bool touches(float mx, float my, const State& s) {
  return std::fabs(mx - s.x) + std::fabs(my - s.y) < 1.0;
}

}  // namespace

State initial_state(const Level& level) {
  State s;
  s.x = 1;
  s.y = 1;
  s.last_y = s.y;
  s.num_enemies = static_cast<int32_t>(level.enemies.size());
  for (int i = 0; i < s.num_enemies; ++i) s.enemies[i] = {level.enemies[i].x, level.enemies[i].vx};
  return s;
}

StepOutcome step(const Level& level, State& s, int move_code) {
  StepOutcome out;
  EndCause end = s.pending;  // the coin or lava, touched in the last step
  for (int i = 0; i < s.num_enemies; ++i) {
    move_walker(level, level.enemies[i].y, s.enemies[i]);
    if (touches(s.enemies[i].x, level.enemies[i].y, s) && end == EndCause::None)
      end = EndCause::Enemy;
  }
  for (const Cell& saw : level.saws)
    if (touches(static_cast<float>(saw.x), static_cast<float>(saw.y), s) && end == EndCause::None)
      end = EndCause::Saw;

  const EndCause before_move = s.pending;
  Move m;
  m.dx = move_code / 3 - 1;
  m.dy = move_code % 3 - 1;
  move_agent(level, s, m);
  s.supported = m.support;
  s.last_y = s.y;
  ++s.time;

  out.reward = m.reward;
  if (end != EndCause::None) {
    out.done = true;
    out.cause = end;
  } else if (s.pending != before_move) {
    out.late_end = true;
    out.cause = s.pending;
  }
  return out;
}

}  // namespace ilpo::envs::coinrun::rules2018
