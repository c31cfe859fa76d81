#pragma once
/// Greedy one-step lookahead towards demonstrated successors, a method that learns from states
/// only and plans with the simulator. In state s it takes the `neighbours` demonstrated states
/// nearest to s, averages their demonstrated successors into a target s*, tries every action on
/// a copy of the environment (Env::clone) and takes the action whose next state is nearest to s*
/// (ties: the lowest action). It never reads the demonstrations' actions and does not learn
/// online. Deterministic: it draws no random numbers, so it uses no seed stream.

#include <cstdint>
#include <string>
#include <vector>

#include "demonstrations.h"
#include "envs/env_spec.h"
#include "ilpo/methods/method.h"

namespace line_walk {

enum class Distance { Euclidean, Manhattan };

/// The config section `lookahead`; each field's value here is its key's default.
struct LookaheadOptions {
  int neighbours = 10;                      ///< lookahead.neighbours
  Distance distance = Distance::Euclidean;  ///< lookahead.distance
};

class LookaheadMethod : public ilpo::methods::Method {
 public:
  LookaheadMethod(LookaheadOptions options, const ilpo::envs::EnvSpec& spec,
                  DemonstratedTransitions demonstrations);

  std::string name() const override { return "lookahead"; }
  bool learns_online() const override { return false; }
  int act_online(const ilpo::envs::Env& env, const ilpo::envs::Observation& observation) override;
  void observe_online(const ilpo::methods::OnlineTransition&) override {}
  void act_greedy(ilpo::envs::VectorEnv& envs, std::vector<int>& actions) override;
  std::vector<ilpo::methods::Metric> metrics() const override;

  /// The action for `env`'s current state, whose observation is `observation`.
  int act(const ilpo::envs::Env& env, const std::vector<float>& observation) const;

 private:
  double distance(const float* a, const float* b) const;

  LookaheadOptions options_;
  int num_actions_;
  DemonstratedTransitions demonstrations_;
};

}  // namespace line_walk
