#include "envs/coinrun/coinrun_env.h"

#include <stdexcept>

#include "base/input_error.h"
#include "envs/coinrun/coinrun2018_level.h"

namespace ilpo::envs::coinrun {

namespace {

constexpr int kHeaderValues = 11;  // seed, 9 agent values, enemy count
constexpr int k2018Values = 3;     // coinrun2018: spring, coin_taken, pending

EnvSpec coinrun_spec(const CoinRunOptions& o) {
  EnvSpec spec;
  spec.name = "CoinRun";
  spec.observation_space.dtype = ObsDtype::UInt8;
  spec.observation_space.shape = {o.resolution, o.resolution, 3};
  spec.num_actions = o.action_set == ActionSet::Procgen ? 15 : 7;
  spec.max_episode_steps = o.max_episode_steps;
  // coinrun2018 revision 1: the agent's five poses (coinrun_render.h); before, one sprite.
  spec.observation_revision = o.rules == Rules::CoinRun2018 ? 1 : 0;
  return spec;
}

}  // namespace

CoinRunEnv::CoinRunEnv(CoinRunOptions options) : options_(options), spec_(coinrun_spec(options)) {
  if (options_.resolution != 64 && options_.resolution != 128)
    throw InputError("CoinRun: resolution must be 64 or 128, got " +
                     std::to_string(options_.resolution));
  if (options_.num_levels < 0 || options_.start_level < 0)
    throw InputError("CoinRun: start_level and num_levels must be >= 0");
  if (options_.rules == Rules::CoinRun2018) {
    if (options_.mode != DistributionMode::Easy)
      throw InputError(
          "CoinRun: rules coinrun2018 has no distribution modes (high_difficulty fixes "
          "difficulty 3)");
    if (options_.action_set == ActionSet::Procgen)
      throw InputError(
          "CoinRun: rules coinrun2018 has 7 actions (action_set original or paper), not "
          "procgen's 15");
  } else if (options_.high_difficulty || options_.late_done) {
    throw InputError(
        "CoinRun: high_difficulty and done_timing late are coinrun2018 rules (procgen's ends "
        "promptly; its modes are distribution_mode)");
  }
  load_level(static_cast<uint32_t>(options_.start_level));
  state_ = initial_state(*level_);
}

void CoinRunEnv::load_level(uint32_t level_seed) {
  if (level_ && level_->seed == level_seed) return;  // repeated levels keep their drawing
  level_ =
      std::make_shared<const Level>(options_.rules == Rules::CoinRun2018
                                        ? generate_level_2018(level_seed, options_.high_difficulty)
                                        : generate_level(level_seed, options_.mode));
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
  if (options_.action_set == ActionSet::Original) return kOriginalMoves[action];
  return action < 9 ? action : move::kNone;
}

int CoinRunEnv::action_for_move(int move_code) const {
  if (options_.action_set == ActionSet::Procgen) return move_code;
  const int* moves = options_.action_set == ActionSet::Paper ? kPaperMoves : kOriginalMoves;
  for (int a = 0; a < 7; ++a)
    if (moves[a] == move_code) return a;
  return -1;
}

void CoinRunEnv::step_dynamics(int action, StepResult& result) {
  const StepOutcome out = coinrun::step(*level_, state_, move_for_action(action));
  result.reward = out.reward;
  result.terminated = out.done || (out.late_end && !options_.late_done);
  last_cause_ = result.terminated ? out.cause : EndCause::None;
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
  if (options_.rules == Rules::CoinRun2018) {
    v.push_back(s.spring);
    v.push_back(s.coin_taken ? 1.0 : 0.0);
    v.push_back(static_cast<double>(s.pending));
  }
  return v;
}

void CoinRunEnv::load_state_vector(const std::vector<double>& v) {
  if (v.size() < kHeaderValues)
    throw std::invalid_argument("CoinRun: state vector needs at least 11 values");
  const int n = static_cast<int>(v[10]);
  const int extra = options_.rules == Rules::CoinRun2018 ? k2018Values : 0;
  if (n < 0 || n > kMaxEnemies || v.size() != static_cast<size_t>(kHeaderValues + 2 * n + extra))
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
  if (extra > 0) {
    const size_t at = kHeaderValues + 2 * static_cast<size_t>(n);
    s.spring = static_cast<float>(v[at]);
    s.coin_taken = v[at + 1] != 0;
    const int pending = static_cast<int>(v[at + 2]);
    if (pending < 0 || pending > static_cast<int>(EndCause::OutOfWorld))
      throw std::invalid_argument("CoinRun: state vector's pending end is not an EndCause");
    s.pending = static_cast<EndCause>(pending);
  }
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
       "the CoinRun platformer from pixels (uint8 RGB), procgen's or the original 2018 game's "
       "(rules); reward 10 for the coin; 7 actions (left, right, jump, down, jump-left, "
       "jump-right, no-op) or procgen's 15",
       {{"rules", "procgen",
         "procgen (procgen's levels and physics) or coinrun2018 (the original 2018 game's, "
         "the ILPO paper's: its level generator, spring jump, 2 sub-steps, ledge-turning "
         "walkers)"},
        {"distribution_mode", "easy",
         "procgen rules: easy or hard (hard: enemies on flat ground, themes)"},
        {"high_difficulty", "false", "coinrun2018 rules: every level at difficulty 3"},
        {"done_timing", "auto",
         "auto, late or prompt: late ends an episode in the step after the coin or lava is "
         "touched, as the 2018 game does (coinrun2018 rules only; auto: late for coinrun2018, "
         "prompt for procgen)"},
        {"start_level", "0", "first level seed"},
        {"num_levels", "0", "number of level seeds from start_level; 0: unlimited"},
        {"resolution", "128", "observation height and width: 64 or 128"},
        {"paint_velocity", "true", "paint the agent's velocity in the top-left corner"},
        {"action_set", "paper",
         "paper (7 actions), original (the 2018 game's 7 in its order: no-op, right, left, "
         "jump, jump-right, jump-left, down) or procgen (15; procgen rules only)"}},
       [](const ParamReader& p) {
         CoinRunOptions o;
         o.rules = p.get_choice("rules", {"procgen", "coinrun2018"}) == "coinrun2018"
                       ? Rules::CoinRun2018
                       : Rules::Procgen;
         o.high_difficulty = p.get_bool("high_difficulty");
         const std::string timing = p.get_choice("done_timing", {"auto", "late", "prompt"});
         o.late_done = timing == "late" || (timing == "auto" && o.rules == Rules::CoinRun2018);
         o.mode = p.get_choice("distribution_mode", {"easy", "hard"}) == "hard"
                      ? DistributionMode::Hard
                      : DistributionMode::Easy;
         o.start_level = p.get_int("start_level");
         o.num_levels = p.get_int("num_levels");
         o.resolution = p.get_int("resolution");
         o.paint_velocity = p.get_bool("paint_velocity");
         const std::string actions = p.get_choice("action_set", {"paper", "original", "procgen"});
         o.action_set = actions == "procgen"    ? ActionSet::Procgen
                        : actions == "original" ? ActionSet::Original
                                                : ActionSet::Paper;
         o.max_episode_steps = resolve_time_limit(p, 1000);
         return std::make_unique<CoinRunEnv>(o);
       }});
}

}  // namespace ilpo::envs::coinrun
