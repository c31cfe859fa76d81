#include "envs/experts/coinrun_planner.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <unordered_set>

#include "base/input_error.h"

namespace ilpo::envs {

namespace {

using coinrun::EnemyState;
using coinrun::Level;
using coinrun::State;

/// A macro-action: its first move, then `rest` for its other steps.
struct Macro {
  int first, rest;
};

/// procgen's macro-actions repeat one move. Down is left out: it only matters for dropping
/// through crates, which walking off them does as well.
constexpr Macro kProcgenMacros[] = {{coinrun::move::kRight, coinrun::move::kRight},
                                    {coinrun::move::kJumpRight, coinrun::move::kJumpRight},
                                    {coinrun::move::kNone, coinrun::move::kNone},
                                    {coinrun::move::kJump, coinrun::move::kJump},
                                    {coinrun::move::kLeft, coinrun::move::kLeft},
                                    {coinrun::move::kJumpLeft, coinrun::move::kJumpLeft}};
/// The 2018 game charges a jump while jump is held and fires it on the next step without it, so
/// its jumps are one step of jump and then right, none or left.
constexpr Macro k2018Macros[] = {
    {coinrun::move::kRight, coinrun::move::kRight}, {coinrun::move::kJump, coinrun::move::kRight},
    {coinrun::move::kNone, coinrun::move::kNone},   {coinrun::move::kJump, coinrun::move::kNone},
    {coinrun::move::kLeft, coinrun::move::kLeft},   {coinrun::move::kJump, coinrun::move::kLeft}};
constexpr int kNumMacros = 6;
static_assert(sizeof(kProcgenMacros) / sizeof(Macro) == kNumMacros, "six macros a rule set");
static_assert(sizeof(k2018Macros) / sizeof(Macro) == kNumMacros, "six macros a rule set");

const Macro* macros_for(const Level& level) {
  return level.rules == coinrun::Rules::CoinRun2018 ? k2018Macros : kProcgenMacros;
}

int macro_move(const Macro& m, int k) {
  return k == 0 ? m.first : m.rest;
}

/// Estimated steps to the coin: the horizontal gap at full speed plus the climb still needed.
float heuristic(const Level& level, const State& s) {
  if (level.rules == coinrun::Rules::CoinRun2018) {  // the box's corner touches the coin's cell
    const float dx = std::max(0.0f, static_cast<float>(level.coin.x - 1) - s.x);
    const float up = std::max(0.0f, static_cast<float>(level.coin.y) - s.y);
    return dx / coinrun::kMaxSpeed + up;
  }
  const float dx = std::max(0.0f, (static_cast<float>(level.coin.x) - 0.5f) - s.x);
  const float up = std::max(0.0f, static_cast<float>(level.coin.y) - (s.y + coinrun::kAgentRy));
  return dx / coinrun::kMaxSpeed + up;
}

uint64_t mix(uint64_t h, uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h *= 0xbf58476d1ce4e5b9ULL;
  return h ^ (h >> 31);
}

int64_t quantise(float v, float scale) {
  return std::lround(v * scale);
}

/// The coarse state: agent position to 0.2 tiles, velocity to 0.1 / 0.2 tiles per step, the
/// crate flag (coinrun2018: the charged spring), and the enemies close enough to matter
/// (position to 0.5 tiles and direction).
uint64_t state_key(const Level& level, const State& s) {
  uint64_t h = mix(0, static_cast<uint64_t>(quantise(s.x, 5)));
  h = mix(h, static_cast<uint64_t>(quantise(s.y, 5)));
  h = mix(h, static_cast<uint64_t>(quantise(s.vx, 10)));
  h = mix(h, static_cast<uint64_t>(quantise(s.vy, 5)));
  h = mix(h, s.on_crate ? 1 : 0);
  if (level.rules == coinrun::Rules::CoinRun2018) h = mix(h, s.spring > 0 ? 1 : 0);
  for (int i = 0; i < s.num_enemies; ++i) {
    const EnemyState& e = s.enemies[i];
    if (std::fabs(e.x - s.x) > 8 || std::fabs(level.enemies[i].y - s.y) > 8) continue;
    h = mix(h, static_cast<uint64_t>(i) << 32 | static_cast<uint64_t>(quantise(e.x, 2)) << 1 |
                   (e.vx > 0 ? 1 : 0));
  }
  return h;
}

/// Search nodes keep the agent inline and the enemies in one shared pool, so that a node costs
/// tens of bytes rather than a whole State.
struct Node {
  float x, y, vx, vy, last_y, spring;
  int32_t time;
  bool on_crate, supported, facing_right, coin_taken;
  coinrun::EndCause pending;
  int32_t parent;
  int32_t steps;  ///< steps taken from the search start
  uint8_t macro;
};

class NodeStore {
 public:
  explicit NodeStore(int num_enemies) : num_enemies_(num_enemies) {}
  int add(const State& s, int parent, int steps, int macro) {
    nodes_.push_back({s.x, s.y, s.vx, s.vy, s.last_y, s.spring, s.time, s.on_crate, s.supported,
                      s.facing_right, s.coin_taken, s.pending, parent, steps,
                      static_cast<uint8_t>(macro)});
    enemies_.insert(enemies_.end(), s.enemies.begin(), s.enemies.begin() + num_enemies_);
    return static_cast<int>(nodes_.size()) - 1;
  }
  void load(int index, State& s) const {
    const Node& n = nodes_[index];
    s.x = n.x, s.y = n.y, s.vx = n.vx, s.vy = n.vy, s.last_y = n.last_y, s.time = n.time;
    s.on_crate = n.on_crate, s.supported = n.supported, s.facing_right = n.facing_right;
    s.spring = n.spring, s.coin_taken = n.coin_taken, s.pending = n.pending;
    s.num_enemies = num_enemies_;
    std::copy_n(enemies_.begin() + static_cast<size_t>(index) * num_enemies_, num_enemies_,
                s.enemies.begin());
  }
  const Node& operator[](int index) const { return nodes_[index]; }

 private:
  int num_enemies_;
  std::vector<Node> nodes_;
  std::vector<EnemyState> enemies_;
};

/// The moves from the search start to node `index` (then the first `tail_steps` steps of macro
/// `tail_macro`), replayed to record the predicted states.
CoinRunPlan make_plan(const Level& level, const State& start, const NodeStore& nodes, int index,
                      int tail_macro, int tail_steps, const CoinRunPlannerOptions& options) {
  const Macro* macros = macros_for(level);
  CoinRunPlan plan;
  for (int k = tail_steps - 1; k >= 0; --k) plan.moves.push_back(macro_move(macros[tail_macro], k));
  for (int i = index; nodes[i].parent >= 0; i = nodes[i].parent)
    for (int k = options.macro_steps - 1; k >= 0; --k)
      plan.moves.push_back(macro_move(macros[nodes[i].macro], k));
  std::reverse(plan.moves.begin(), plan.moves.end());
  State s = start;
  for (int m : plan.moves) {
    coinrun::step(level, s, m);
    plan.states.push_back(s);
  }
  return plan;
}

}  // namespace

CoinRunPlan CoinRunPlanner::search(const Level& level, const State& start, int steps_left,
                                   const CoinRunPlannerOptions& options) {
  NodeStore nodes(start.num_enemies);
  using Entry = std::pair<float, int>;  // (f, node), smallest f first
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  std::unordered_set<uint64_t> seen;
  seen.reserve(static_cast<size_t>(options.max_expansions) * 4);

  const int root = nodes.add(start, -1, 0, 0);
  open.push({0.0f, root});
  seen.insert(state_key(level, start));
  int best = root;
  float best_h = heuristic(level, start);
  const float w = static_cast<float>(options.heuristic_weight);

  const Macro* macros = macros_for(level);
  int expansions = 0;
  State s, child;
  while (!open.empty() && expansions < options.max_expansions) {
    const int index = open.top().second;
    open.pop();
    ++expansions;
    nodes.load(index, s);
    const int steps = nodes[index].steps;
    for (int macro = 0; macro < kNumMacros; ++macro) {
      child = s;
      bool dead = false;
      int taken = 0;
      for (; taken < options.macro_steps && !dead; ++taken) {
        const coinrun::StepOutcome out =
            coinrun::step(level, child, macro_move(macros[macro], taken));
        if (out.reward > 0 && steps + taken + 1 <= steps_left) {  // the coin
          CoinRunPlan plan = make_plan(level, start, nodes, index, macro, taken + 1, options);
          plan.reaches_coin = true;
          plan.expansions = expansions;
          return plan;
        }
        dead = out.done || out.late_end;
      }
      if (dead || steps + taken > steps_left) continue;
      if (!seen.insert(state_key(level, child)).second) continue;
      const float h = heuristic(level, child);
      const int c = nodes.add(child, index, steps + taken, macro);
      open.push({static_cast<float>(steps + taken) + w * h, c});
      if (h < best_h) best_h = h, best = c;
    }
  }
  CoinRunPlan plan = make_plan(level, start, nodes, best, 0, 0, options);
  plan.expansions = expansions;
  return plan;
}

void CoinRunPlanner::begin_episode() {
  plan_ = {};
  cursor_ = 0;
}

int CoinRunPlanner::act(const Env& env, const Observation&) {
  const auto* coinrun_env = dynamic_cast<const coinrun::CoinRunEnv*>(&env);
  if (!coinrun_env)
    throw InputError("the planner expert needs a CoinRun environment, got " + env.spec().name);
  const State& now = coinrun_env->state();
  const uint32_t level_seed = coinrun_env->level().seed;
  const bool on_plan = cursor_ < plan_.moves.size() && plan_level_ == level_seed &&
                       now == (cursor_ == 0 ? plan_start_ : plan_.states[cursor_ - 1]);
  if (!on_plan) {
    const int steps_left = env.spec().max_episode_steps - env.elapsed_steps();
    plan_ = search(coinrun_env->level(), now, steps_left, options_);
    ++searches_;
    plan_start_ = now;
    plan_level_ = level_seed;
    cursor_ = 0;
    if (plan_.moves.empty()) return coinrun_env->action_for_move(coinrun::move::kRight);
  }
  return coinrun_env->action_for_move(plan_.moves[cursor_++]);
}

}  // namespace ilpo::envs
