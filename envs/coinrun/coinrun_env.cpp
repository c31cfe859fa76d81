#include "envs/coinrun/coinrun_env.h"

#include <stdexcept>

#include "base/input_error.h"

namespace ilpo::envs::coinrun {

namespace {

constexpr int kHeaderValues = 11;  // seed, 9 agent values, enemy count

EnvSpec coinrun_spec(const CoinRunOptions& o) {
  EnvSpec spec;
  spec.name = "CoinRun";
  spec.observation_space.dtype = ObsDtype::UInt8;
  spec.observation_space.shape = {o.resolution, o.resolution, 3};
  spec.num_actions = o.action_set == ActionSet::Paper ? 7 : 15;
  spec.max_episode_steps = o.max_episode_steps;
  return spec;
}

}  // namespace

CoinRunEnv::CoinRunEnv(CoinRunOptions options) : options_(options), spec_(coinrun_spec(options)) {
  if (options_.resolution != 64 && options_.resolution != 128)
    throw InputError("CoinRun: resolution must be 64 or 128, got " +
                     std::to_string(options_.resolution));
  if (options_.num_levels < 0 || options_.start_level < 0)
    throw InputError("CoinRun: start_level and num_levels must be >= 0");
  load_level(static_cast<uint32_t>(options_.start_level));
  state_ = initial_state(*level_);
}

void CoinRunEnv::load_level(uint32_t level_seed) {
  if (level_ && level_->seed == level_seed) return;  // repeated levels keep their drawing
  level_ = std::make_shared<const Level>(generate_level(level_seed, options_.mode));
  renderer_ = std::make_shared<const Renderer>(*level_, options_.resolution);
}

void CoinRunEnv::reset_state() {
  uint32_t level_seed;
  if (has_pending_level_) {
    level_seed = pending_level_;
    has_pending_level_ = false;
  } else if (options_.num_levels > 0) {
    level_seed = static_cast<uint32_t>(options_.start_level) +
                 static_cast<uint32_t>(rng_.uniform_int(options_.num_levels));
  } else {
    level_seed = static_cast<uint32_t>(rng_.uniform_int(0x7fffffff));
  }
  load_level(level_seed);
  state_ = initial_state(*level_);
  last_cause_ = EndCause::None;
}

void CoinRunEnv::reset_to_level(uint32_t level_seed, Observation& observation) {
  pending_level_ = level_seed;
  has_pending_level_ = true;
  reset(std::nullopt, observation);
}

int CoinRunEnv::move_for_action(int action) const {
  if (options_.action_set == ActionSet::Paper) return kPaperMoves[action];
  return action < 9 ? action : move::kNone;
}

int CoinRunEnv::action_for_move(int move_code) const {
  if (options_.action_set == ActionSet::Procgen) return move_code;
  for (int a = 0; a < 7; ++a)
    if (kPaperMoves[a] == move_code) return a;
  return -1;
}

void CoinRunEnv::step_dynamics(int action, StepResult& result) {
  const StepOutcome out = coinrun::step(*level_, state_, move_for_action(action));
  result.reward = out.reward;
  result.terminated = out.done;
  last_cause_ = out.cause;
}

void CoinRunEnv::observe(Observation& observation) const {
  observation.values.clear();
  observation.pixels.resize(static_cast<size_t>(options_.resolution) * options_.resolution * 3);
  renderer_->render(*level_, state_, options_.paint_velocity, observation.pixels.data());
}

std::vector<double> CoinRunEnv::state_vector() const {
  const State& s = state_;
  std::vector<double> v = {static_cast<double>(level_->seed),
                           s.x,
                           s.y,
                           s.vx,
                           s.vy,
                           s.last_y,
                           s.on_crate ? 1.0 : 0.0,
                           s.supported ? 1.0 : 0.0,
                           s.facing_right ? 1.0 : 0.0,
                           static_cast<double>(s.time),
                           static_cast<double>(s.num_enemies)};
  for (int i = 0; i < s.num_enemies; ++i) {
    v.push_back(s.enemies[i].x);
    v.push_back(s.enemies[i].vx);
  }
  return v;
}

void CoinRunEnv::load_state_vector(const std::vector<double>& v) {
  if (v.size() < kHeaderValues)
    throw std::invalid_argument("CoinRun: state vector needs at least 11 values");
  const int n = static_cast<int>(v[10]);
  if (n < 0 || n > kMaxEnemies || v.size() != static_cast<size_t>(kHeaderValues + 2 * n))
    throw std::invalid_argument("CoinRun: state vector length does not match its enemy count");
  load_level(static_cast<uint32_t>(v[0]));
  if (n != static_cast<int>(level_->enemies.size()))
    throw std::invalid_argument("CoinRun: state vector's enemy count differs from the level's");
  State s;
  s.x = static_cast<float>(v[1]);
  s.y = static_cast<float>(v[2]);
  s.vx = static_cast<float>(v[3]);
  s.vy = static_cast<float>(v[4]);
  s.last_y = static_cast<float>(v[5]);
  s.on_crate = v[6] != 0;
  s.supported = v[7] != 0;
  s.facing_right = v[8] != 0;
  s.time = static_cast<int32_t>(v[9]);
  s.num_enemies = n;
  for (int i = 0; i < n; ++i)
    s.enemies[i] = {static_cast<float>(v[kHeaderValues + 2 * i]),
                    static_cast<float>(v[kHeaderValues + 2 * i + 1])};
  state_ = s;
  last_cause_ = EndCause::None;
}

void CoinRunEnv::restore(const Snapshot& snapshot) {
  load_level(snapshot.level_seed);
  // Through the base class, which owns the step count; the vector round trip is exact (floats
  // widen to doubles and back).
  state_ = snapshot.state;
  set_state_vector(state_vector(), snapshot.elapsed_steps);
}

void register_coinrun(EnvRegistry& registry) {
  registry.add(
      {"CoinRun",
       "procgen's CoinRun platformer from pixels (uint8 RGB); reward 10 for the coin; "
       "7 actions (left, right, jump, down, jump-left, jump-right, no-op) or procgen's 15",
       {{"distribution_mode", "easy", "easy or hard (hard: enemies on flat ground, themes)"},
        {"start_level", "0", "first level seed"},
        {"num_levels", "0", "number of level seeds from start_level; 0: unlimited"},
        {"resolution", "128", "observation height and width: 64 or 128"},
        {"paint_velocity", "true", "paint the agent's velocity in the top-left corner"},
        {"action_set", "paper", "paper (7 actions) or procgen (15)"}},
       [](const ParamReader& p) {
         CoinRunOptions o;
         o.mode = p.get_choice("distribution_mode", {"easy", "hard"}) == "hard"
                      ? DistributionMode::Hard
                      : DistributionMode::Easy;
         o.start_level = p.get_int("start_level");
         o.num_levels = p.get_int("num_levels");
         o.resolution = p.get_int("resolution");
         o.paint_velocity = p.get_bool("paint_velocity");
         o.action_set = p.get_choice("action_set", {"paper", "procgen"}) == "procgen"
                            ? ActionSet::Procgen
                            : ActionSet::Paper;
         o.max_episode_steps = resolve_time_limit(p, 1000);
         return std::make_unique<CoinRunEnv>(o);
       }});
}

}  // namespace ilpo::envs::coinrun
