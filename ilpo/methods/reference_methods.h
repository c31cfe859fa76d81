#pragma once
/// The two reference methods of every learning curve: uniformly random actions and the expert
/// that produced the demonstrations. Neither learns; both act through the Method interface so the
/// runner treats them like any other method.

#include <memory>
#include <vector>

#include "envs/experts/expert.h"
#include "envs/random.h"
#include "ilpo/methods/method.h"

namespace ilpo::methods {

class RandomMethod : public Method {
 public:
  RandomMethod(int num_actions, uint64_t seed) : num_actions_(num_actions), rng_(seed) {}
  std::string name() const override { return "random"; }
  bool learns_online() const override { return false; }
  int act_online(const envs::Env&, const envs::Observation&) override {
    return rng_.uniform_int(num_actions_);
  }
  void observe_online(const OnlineTransition&) override {}
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override;

 private:
  int num_actions_;
  envs::Rng rng_;
};

/// One expert instance per env copy, since experts may keep per-episode state (a plan).
class ExpertMethod : public Method {
 public:
  ExpertMethod(std::string expert_name, envs::EnvSpec spec)
      : expert_name_(std::move(expert_name)), spec_(std::move(spec)) {}
  std::string name() const override { return "expert"; }
  bool learns_online() const override { return false; }
  int act_online(const envs::Env& env, const envs::Observation& observation) override;
  void observe_online(const OnlineTransition&) override {}
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override;

 private:
  envs::Expert& expert_for(size_t copy, const envs::Env& env);
  std::string expert_name_;
  envs::EnvSpec spec_;
  std::vector<std::unique_ptr<envs::Expert>> experts_;  ///< [0] also serves act_online
};

}  // namespace ilpo::methods
