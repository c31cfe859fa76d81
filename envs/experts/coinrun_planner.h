#pragma once
/// A planning expert for CoinRun: best-first search over short macro-actions on copies of the
/// simulator state (coinrun::State is a value type, so a copy is a snapshot and an assignment
/// a restore), with a coarse state hash to prune revisits.
///
/// The simulator is deterministic, so a found plan is followed open-loop while the env's state
/// matches the state the plan predicted; any mismatch (a noisy action injected by `ilpo collect`,
/// a new episode) triggers a new search from the current state. When the search budget runs out
/// before the coin is found, the plan leads to the most promising state seen, and the search
/// resumes from there.

#include <cstdint>
#include <vector>

#include "envs/coinrun/coinrun_env.h"
#include "envs/experts/expert.h"

namespace ilpo::envs {

struct CoinRunPlannerOptions {
  int max_expansions = 6000;      ///< nodes expanded per search
  int macro_steps = 3;            ///< each macro-action repeats one move this many steps
  double heuristic_weight = 2.0;  ///< f = steps + weight * estimated steps to the coin
};

/// What one search found.
struct CoinRunPlan {
  std::vector<int> moves;              ///< procgen move codes, one per step
  std::vector<coinrun::State> states;  ///< the state after each move
  bool reaches_coin = false;
  int expansions = 0;
};

class CoinRunPlanner : public Expert {
 public:
  explicit CoinRunPlanner(CoinRunPlannerOptions options = {}) : options_(options) {}

  std::string name() const override { return "planner"; }
  void begin_episode() override;
  /// `env` must be a coinrun::CoinRunEnv (throws ilpo::InputError otherwise).
  int act(const Env& env, const Observation& observation) override;

  /// Searches from `start` for a move sequence that touches the coin within `steps_left`.
  static CoinRunPlan search(const coinrun::Level& level, const coinrun::State& start,
                            int steps_left, const CoinRunPlannerOptions& options);

  /// Searches run since construction (for measurements).
  int64_t searches() const { return searches_; }

 private:
  CoinRunPlannerOptions options_;
  CoinRunPlan plan_;
  coinrun::State plan_start_;
  uint32_t plan_level_ = 0;
  size_t cursor_ = 0;
  int64_t searches_ = 0;
};

}  // namespace ilpo::envs
