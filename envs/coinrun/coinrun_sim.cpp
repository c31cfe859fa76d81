#include "envs/coinrun/coinrun_sim.h"

#include <algorithm>
#include <cmath>

#include "envs/coinrun/coinrun2018_sim.h"

namespace ilpo::envs::coinrun {

namespace {

/// Cells whose (open) unit square can overlap the agent's box; the caller checks exactly.
struct CellRange {
  int x0, x1, y0, y1;
};
CellRange cells_near_agent(const State& s) {
  return {static_cast<int>(std::floor(s.x - kAgentRx)) - 1,
          static_cast<int>(std::floor(s.x + kAgentRx)) + 1,
          static_cast<int>(std::floor(s.y - kAgentRy)) - 1,
          static_cast<int>(std::floor(s.y + kAgentRy)) + 1};
}

/// procgen's has_collision between the agent and the entity filling cell (cx, cy).
bool overlaps_cell(const State& s, int cx, int cy, float margin) {
  const float ex = static_cast<float>(cx) + 0.5f;
  const float ey = static_cast<float>(cy) + 0.5f;
  return std::fabs(s.x - ex) < (kAgentRx + kEntityRadius) + margin &&
         std::fabs(s.y - ey) < (kAgentRy + kEntityRadius) + margin;
}

/// One sub-step of the agent by (dx, dy) (procgen's sub_step). Returns whether it was blocked.
bool agent_sub_step(const Level& level, State& s, float dx, float dy, int action_vy) {
  float nx = s.x + dx;
  float ny = s.y + dy;
  const bool horizontal = dx != 0;
  bool block = false;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      block = block || is_wall(level.tile_at(nx + kAgentRx * kCornerMargin * (2 * i - 1),
                                             ny + kAgentRy * kCornerMargin * (2 * j - 1)));
  if (block) {  // snap to the tile edge
    if (horizontal)
      nx = dx > 0 ? std::floor(nx + kAgentRx) - kAgentRx : std::ceil(nx - kAgentRx) + kAgentRx;
    else
      ny = dy > 0 ? std::floor(ny + kAgentRy) - kAgentRy : std::ceil(ny - kAgentRy) + kAgentRy;
  }
  s.x = nx;
  s.y = ny;

  // Crates block only falling agents that were above them and are not pressing down.
  if (horizontal || s.vy >= 0 || action_vy < 0) return block;
  const CellRange r = cells_near_agent(s);
  int land_top = -1;
  for (int cx = r.x0; cx <= r.x1; ++cx)
    for (int cy = r.y0; cy <= r.y1; ++cy) {
      if (!(level.object(cx, cy) & kCrateBit) || !overlaps_cell(s, cx, cy, kPosEps)) continue;
      const int top = cy + 1;
      if (s.last_y >= static_cast<float>(top) + kAgentRy) land_top = std::max(land_top, top);
    }
  if (land_top < 0) return block;
  s.y = static_cast<float>(land_top) + kAgentRy;
  s.vy = 0;
  s.on_crate = true;
  return true;
}

/// procgen's basic_step_object for the agent: n sub-steps, velocity scaled by the unblocked
/// fraction.
void move_agent(const Level& level, State& s, int action_vx, int action_vy) {
  int n = static_cast<int>(4 * std::sqrt(s.vx * s.vx + s.vy * s.vy));
  if (n < 4) n = 4;
  const float pct = 1.0f / static_cast<float>(n);
  bool x_first = std::fabs(s.vx) >= std::fabs(s.vy);
  if (action_vx != 0) x_first = true;
  if (action_vy != 0) x_first = false;
  int x_free = 0, y_free = 0;
  for (int k = 0; k < n; ++k) {
    bool bx, by;
    if (x_first) {
      bx = agent_sub_step(level, s, s.vx * pct, 0, action_vy);
      by = agent_sub_step(level, s, 0, s.vy * pct, action_vy);
    } else {
      by = agent_sub_step(level, s, 0, s.vy * pct, action_vy);
      bx = agent_sub_step(level, s, s.vx * pct, 0, action_vy);
    }
    if (!bx) ++x_free;
    if (!by) ++y_free;
    if (bx && by) break;
  }
  s.vx *= static_cast<float>(x_free) / static_cast<float>(n);
  s.vy *= static_cast<float>(y_free) / static_cast<float>(n);
}

/// An enemy walks 4 sub-steps (max(4, int(4 * 0.15))) and reflects off walls and barriers.
void move_enemy(const Level& level, float y, EnemyState& e) {
  constexpr int kSubSteps = 4;
  constexpr float r = kEntityRadius;
  for (int k = 0; k < kSubSteps; ++k) {
    const float dx = e.vx * (1.0f / kSubSteps);
    float nx = e.x + dx;
    bool reflect = false;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        const Tile t = level.tile_at(nx + r * kCornerMargin * (2 * i - 1),
                                     y + r * kCornerMargin * (2 * j - 1));
        reflect = reflect || is_wall(t) || t == Tile::EnemyBarrier;
      }
    if (reflect) {
      const float delta = dx < 0 ? std::ceil(nx - r) - (nx - r) : std::floor(nx + r) - (nx + r);
      e.vx = -e.vx;
      nx += 2 * delta;
    }
    e.x = nx;
  }
}

bool out_of_world(const State& s) {
  return s.x + kAgentRx < 0 || s.y + kAgentRy < 0 || s.x - kAgentRx > kWorldWidth ||
         s.y - kAgentRy > kWorldHeight;
}

}  // namespace

bool operator==(const State& a, const State& b) {
  if (a.x != b.x || a.y != b.y || a.vx != b.vx || a.vy != b.vy || a.last_y != b.last_y ||
      a.on_crate != b.on_crate || a.supported != b.supported || a.facing_right != b.facing_right ||
      a.time != b.time || a.num_enemies != b.num_enemies || a.spring != b.spring ||
      a.coin_taken != b.coin_taken || a.pending != b.pending)
    return false;
  for (int i = 0; i < a.num_enemies; ++i)
    if (a.enemies[i].x != b.enemies[i].x || a.enemies[i].vx != b.enemies[i].vx) return false;
  return true;
}

State initial_state(const Level& level) {
  if (level.rules == Rules::CoinRun2018) return rules2018::initial_state(level);
  State s;
  s.x = 1 + kAgentRx;
  s.y = 1 + kAgentRy;
  s.last_y = s.y;
  s.num_enemies = static_cast<int32_t>(level.enemies.size());
  for (int i = 0; i < s.num_enemies; ++i) s.enemies[i] = {level.enemies[i].x, level.enemies[i].vx};
  return s;
}

bool has_support(const Level& level, const State& s) {
  if (level.rules == Rules::CoinRun2018) return s.supported;
  const float probe_y = s.y - (kAgentRy + kSupportProbe);
  const bool ground = is_wall(level.tile_at(s.x - (kAgentRx - kSupportProbe), probe_y)) ||
                      is_wall(level.tile_at(s.x + (kAgentRx - kSupportProbe), probe_y));
  return (s.on_crate || ground) && s.vy == 0;
}

StepOutcome step(const Level& level, State& s, int move_code) {
  if (level.rules == Rules::CoinRun2018) return rules2018::step(level, s, move_code);
  const int action_vx = move_code / 3 - 1;
  int action_vy = move_code % 3 - 1;
  if (action_vx > 0) s.facing_right = true;
  if (action_vx < 0) s.facing_right = false;

  const bool support = has_support(level, s);
  s.supported = support;
  s.on_crate = false;
  if (action_vy == 1 && !support) action_vy = 0;  // no jumping from the air

  const float mix = support ? kMixRate : kMixRate * kAirControl;
  s.vx = (1 - mix) * s.vx + mix * kMaxSpeed * static_cast<float>(action_vx);
  if (std::fabs(s.vx) < mix * kMaxSpeed) s.vx = 0;
  if (action_vy > 0)
    s.vy = kMaxJump;
  else if (support)
    s.vy += 0.2f * static_cast<float>(action_vy);
  if (!(support && action_vy > 0)) {
    s.vy -= kGravity;
    s.vy = std::clamp(s.vy, -kMaxJump, kMaxJump);
  }

  for (int i = 0; i < s.num_enemies; ++i) move_enemy(level, level.enemies[i].y, s.enemies[i]);
  move_agent(level, s, action_vx, action_vy);

  StepOutcome out;
  for (int i = 0; i < s.num_enemies; ++i)
    if (std::fabs(s.x - s.enemies[i].x) < kAgentRx + kEntityRadius &&
        std::fabs(s.y - level.enemies[i].y) < kAgentRy + kEntityRadius) {
      out.done = true;
      out.cause = EndCause::Enemy;
    }
  if (!level.saws.empty()) {
    const CellRange r = cells_near_agent(s);
    for (int cx = r.x0; cx <= r.x1; ++cx)
      for (int cy = r.y0; cy <= r.y1; ++cy)
        if ((level.object(cx, cy) & kSawBit) && overlaps_cell(s, cx, cy, 0)) {
          out.done = true;
          out.cause = EndCause::Saw;
        }
  }
  // procgen's check_grid_collisions: the cells under the agent's box shrunk by POS_EPS.
  const int min_x = static_cast<int>(s.x - (kAgentRx + kPosEps));
  const int max_x = static_cast<int>(s.x + (kAgentRx + kPosEps));
  const int min_y = static_cast<int>(s.y - (kAgentRy + kPosEps));
  const int max_y = static_cast<int>(s.y + (kAgentRy + kPosEps));
  bool coin = false;
  for (int cx = min_x; cx <= max_x; ++cx)
    for (int cy = min_y; cy <= max_y; ++cy) {
      const Tile t = level.tile(cx, cy);
      if (t == Tile::Coin) {
        coin = true;
      } else if (is_lava(t)) {
        out.done = true;
        if (out.cause == EndCause::None) out.cause = EndCause::Lava;
      }
    }
  if (coin) {  // the coin's reward counts even when a hazard is touched in the same step
    out.reward = kCoinReward;
    out.done = true;
    out.cause = EndCause::Coin;
  }
  if (out_of_world(s)) {
    out.done = true;
    if (out.cause == EndCause::None) out.cause = EndCause::OutOfWorld;
  }
  s.last_y = s.y;
  ++s.time;
  return out;
}

}  // namespace ilpo::envs::coinrun
