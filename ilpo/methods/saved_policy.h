#pragma once
/// A saved policy of any method, acting greedily from its checkpoint: what `ilpo eval`, `ilpo envs
/// render --policy` and the Python bridge's `ilpo.load_policy` play. Each method whose
/// save_checkpoint writes a policy registers the file, the format tag inside it and a loader
/// (MethodRegistration::policy_file, policy_format, load_policy); load_policy here reads the tag
/// and hands the file to that method's loader, so the caller never says which method it was.
///
/// No LibTorch in this header (the command line and the Python bridge include it): the networks
/// sit behind SavedPolicy::Network, defined in saved_policy_network.h.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_spec.h"
#include "ilpo/methods/method.h"

namespace ilpo::methods {

class SavedPolicy : public Method {
 public:
  struct Network;  ///< the loaded networks' greedy actions (saved_policy_network.h)

  /// `method`: the registered method's name; `observation_shape`: one observation as the networks
  /// read it ({D}, or {C, H, W} for images).
  SavedPolicy(std::string method, std::string path, std::vector<int64_t> observation_shape,
              int num_actions, std::unique_ptr<Network> network);
  ~SavedPolicy() override;

  std::string name() const override { return method_ + "-checkpoint"; }
  const std::string& method() const { return method_; }
  const std::string& path() const { return path_; }
  /// The observations the policy reads, as an environment gives them: float32 [D], or uint8
  /// [H, W, C] images (no bounds).
  const envs::ObservationSpace& observation_space() const { return observation_space_; }
  int num_actions() const { return num_actions_; }
  /// Throws ilpo::InputError naming the file when the policy cannot act in an env of `spec`
  /// (other observations, or another number of actions).
  void check_fits(const envs::EnvSpec& spec) const;

  bool learns_online() const override { return false; }
  int act_online(const envs::Env& env, const envs::Observation& observation) override;
  void observe_online(const OnlineTransition&) override {}
  void act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) override;
  /// Greedy actions for `rows` observations back to back in `observations` (a VectorEnv's
  /// layout: floats in `values` or pixels in `pixels`, as observation_space() says).
  void act(const envs::Observation& observations, int64_t rows, std::vector<int>& actions);
  /// The same from raw memory: `rows` observations of observation_space()'s dtype at `data`.
  void act(const void* data, int64_t rows, std::vector<int>& actions);

 private:
  std::string method_, path_;
  envs::ObservationSpace observation_space_;
  int num_actions_ = 0;
  std::unique_ptr<Network> network_;
};

/// Loads the policy saved at `path`: a checkpoint file (ilpo_step2.pt, bc.pt, bco.pt, lapo.pt or
/// any registered method's), or a run's seed_S directory holding exactly one of them. On `device`
/// ("cpu", "cuda", ...). Throws ilpo::MissingFileError when `path` does not exist or a directory
/// holds no policy, ilpo::InputError for anything else that is wrong with it, each one line
/// naming the file.
std::unique_ptr<SavedPolicy> load_policy(const std::string& path,
                                         const std::string& device = "cpu");

}  // namespace ilpo::methods
