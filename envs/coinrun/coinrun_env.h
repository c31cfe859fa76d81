#pragma once
/// CoinRun as an ilpo environment: procedurally generated platformer levels (coinrun_level.h),
/// procgen's physics (coinrun_sim.h), observed as uint8 RGB images (coinrun_render.h); or, with
/// `rules: coinrun2018`, the original 2018 game's levels and physics (coinrun2018_level.h,
/// coinrun2018_sim.h), the game of the ILPO paper.
///
/// Episode (procgen's src/games/coinrun.cpp): reward 10 and termination on touching the coin;
/// termination with reward 0 on touching lava, a saw or an enemy, or leaving the world; truncation
/// after 1000 steps. Under coinrun2018 rules with `done_timing: late` (its default), the end
/// comes as the 2018 game reports it: the coin's reward in the step that touches it, and the
/// termination (reward 0) in the next step, after which the agent has moved once more; a kill
/// by a saw or a walker terminates in the step it happens. The 2018 game's own timeout (done in
/// step 1002) is not reproduced: the time limit truncates, as for procgen. Each reset picks
/// level_seed = start_level + uniform_int(num_levels) from the env's RNG (num_levels 0: any seed in
/// [0, 2^31 - 1)), so (start_level, num_levels) selects a fixed set of levels.

#include <memory>

#include "envs/coinrun/coinrun_level.h"
#include "envs/coinrun/coinrun_render.h"
#include "envs/coinrun/coinrun_sim.h"
#include "envs/env.h"
#include "envs/random.h"
#include "envs/registry.h"

namespace ilpo::envs::coinrun {

enum class ActionSet {
  Paper,     ///< 7 actions: left, right, jump, down, jump-left, jump-right, no-op
  Procgen,   ///< procgen's 15: move = a % 9 for a < 9 (vx = move / 3 - 1, vy = move % 3 - 1)
  Original,  ///< the 2018 game's 7, in its order: no-op, right, left, jump, jump-right,
             ///< jump-left, down
};

struct CoinRunOptions {
  Rules rules = Rules::Procgen;
  DistributionMode mode = DistributionMode::Easy;  ///< procgen rules
  bool high_difficulty = false;                    ///< coinrun2018 rules: difficulty 3
  bool late_done = false;  ///< coinrun2018 rules: end one step late, as the 2018 game does
  int start_level = 0;
  int num_levels = 0;    ///< 0: unlimited levels
  int resolution = 128;  ///< 64 or 128
  bool paint_velocity = true;
  ActionSet action_set = ActionSet::Paper;
  int max_episode_steps = 1000;
};

/// The paper's 7 actions as procgen move codes, in action-index order.
constexpr int kPaperMoves[7] = {move::kLeft,     move::kRight,     move::kJump, move::kDown,
                                move::kJumpLeft, move::kJumpRight, move::kNone};
/// The 2018 game's 7 actions (its DISCRETE_ACTIONS table) as procgen move codes.
constexpr int kOriginalMoves[7] = {move::kNone,      move::kRight,    move::kLeft, move::kJump,
                                   move::kJumpRight, move::kJumpLeft, move::kDown};

class CoinRunEnv : public Env {
 public:
  explicit CoinRunEnv(CoinRunOptions options);

  const EnvSpec& spec() const override { return spec_; }
  void observe(Observation& observation) const override;
  std::unique_ptr<Env> clone() const override { return std::make_unique<CoinRunEnv>(*this); }

  /// Flat state: level seed, agent (x, y, vx, vy, last_y, on_crate, supported, facing_right,
  /// time), enemy count and (x, vx) per enemy; under coinrun2018 rules then spring, coin_taken
  /// and the pending end. Its length is fixed per level.
  bool has_state_vector() const override { return true; }
  std::vector<double> state_vector() const override;

  /// A cheap copy of everything a step depends on (no RNG, no images).
  struct Snapshot {
    State state;
    uint32_t level_seed = 0;
    int elapsed_steps = 0;
  };
  Snapshot snapshot() const { return {state_, level_->seed, elapsed_steps()}; }
  /// Restores a snapshot taken from an env with the same options (the episode is live after).
  void restore(const Snapshot& snapshot);

  /// Starts an episode on a given level seed (bypassing the level draw).
  void reset_to_level(uint32_t level_seed, Observation& observation);

  const CoinRunOptions& options() const { return options_; }
  const Level& level() const { return *level_; }
  const State& state() const { return state_; }
  /// The procgen move code (0..8) that `action` stands for.
  int move_for_action(int action) const;
  /// An action index that performs `move_code`, or -1 if the action set has none.
  int action_for_move(int move_code) const;
  /// How the last step ended (None while the episode runs).
  EndCause last_end_cause() const { return last_cause_; }

 protected:
  void seed(uint64_t seed) override { rng_.reseed(seed); }
  void reset_state() override;
  void step_dynamics(int action, StepResult& result) override;
  void load_state_vector(const std::vector<double>& state) override;

 private:
  void load_level(uint32_t level_seed);

  CoinRunOptions options_;
  EnvSpec spec_;
  Rng rng_;
  std::shared_ptr<const Level> level_;  ///< immutable, shared by clones
  std::shared_ptr<const Renderer> renderer_;
  State state_;
  EndCause last_cause_ = EndCause::None;
  uint32_t pending_level_ = 0;
  bool has_pending_level_ = false;
};

/// Registers "CoinRun" with its parameters.
void register_coinrun(EnvRegistry& registry);

}  // namespace ilpo::envs::coinrun
