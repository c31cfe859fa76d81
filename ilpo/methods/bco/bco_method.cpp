#include "ilpo/methods/bco/bco_method.h"

#include <filesystem>
#include <limits>

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include "base/input_error.h"
#include "ilpo/common/device.h"
#include "ilpo/common/observation_tensor.h"
#include "ilpo/common/seeding.h"
#include "ilpo/methods/bco/bco_checkpoint.h"
#include "ilpo/methods/observation_fit.h"
#include "ilpo/seed_streams.h"

namespace ilpo::methods {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

torch::Tensor actions_or_undefined(const data::Transitions& t) {
  if (t.size() > 0 && t.actions.defined() && t.actions.numel() == t.size())
    return t.actions.to(torch::kCPU, torch::kInt64);
  return {};
}

}  // namespace

BcoMethod::BcoMethod(BcoOptions options, envs::EnvSpec spec, data::TransitionSplit demonstrations)
    : options_(std::move(options)),
      spec_(std::move(spec)),
      device_(common::resolve_device(options_.device)),
      obs_shape_(common::network_observation_shape(spec_.observation_space)),
      buffer_(obs_shape_),
      explore_rng_(envs::derive_seed(options_.seed, seed_streams::kBcoExplore)),
      inverse_loss_(kNan),
      policy_loss_(kNan),
      inverse_accuracy_(kNan),
      inverse_heldout_accuracy_(kNan),
      label_agreement_(kNan),
      val_label_agreement_(kNan) {
  validate(options_);
  if (spec_.num_actions < 1) throw InputError("bco: " + spec_.name + " has no actions");
  check_observation_fit("bco", options_.net_kind, options_.normalize, spec_);
  if (demonstrations.train.size() == 0) throw InputError("bco: no training demonstrations");
  common::set_torch_threads(options_.threads);
  common::seed_torch(options_.seed);

  // Keep (s, s') only; the actions go to diagnostics, out of reach of the training code.
  demo_states_ = demonstrations.train.states.to(device_, torch::kFloat32);
  demo_next_states_ = demonstrations.train.next_states.to(device_, torch::kFloat32);
  diagnostic_actions_ = actions_or_undefined(demonstrations.train);
  if (demonstrations.validation.size() > 0) {
    val_states_ = demonstrations.validation.states.to(device_, torch::kFloat32);
    val_next_states_ = demonstrations.validation.next_states.to(device_, torch::kFloat32);
    diagnostic_val_actions_ = actions_or_undefined(demonstrations.validation);
  }

  BcoNetworkOptions n;
  n.kind = options_.net_kind;
  n.observation_shape = obs_shape_;
  n.num_actions = spec_.num_actions;
  if (n.kind == nets::NetKind::Conv) n.conv_channels = options_.conv_channels;
  inverse_ = InverseDynamics(n);
  policy_ = BcoPolicy(n);
  inverse_->to(device_);
  policy_->to(device_);
  if (options_.normalize) {
    inverse_->state_norm->fit(torch::cat({demo_states_, demo_next_states_}, 0));
    policy_->state_norm->fit(demo_states_);
  }

  ClassifierTrainerOptions t;
  t.batch_size = options_.batch_size;
  t.adam = options_.adam;
  t.seed = envs::derive_seed(options_.seed, seed_streams::kBcoInverseShuffle);
  const auto inverse = inverse_.ptr();
  inverse_trainer_ = std::make_unique<ClassifierTrainer>(
      ClassifierNetwork{inverse_->parameters(),
                        [inverse](const std::vector<torch::Tensor>& in) {
                          return inverse->forward(in[0], in[1]);
                        },
                        inverse_->dense_layout()},
      t);
  t.seed = envs::derive_seed(options_.seed, seed_streams::kBcoPolicyShuffle);
  const auto policy = policy_.ptr();
  policy_trainer_ = std::make_unique<ClassifierTrainer>(
      ClassifierNetwork{
          policy_->parameters(),
          [policy](const std::vector<torch::Tensor>& in) { return policy->forward(in[0]); },
          policy_->dense_layout()},
      t);
}

torch::Tensor BcoMethod::greedy_actions(const torch::Tensor& raw_states) {
  // The trainer's prediction: the hand-written forward pass where it trains with one (about 5
  // us a row instead of LibTorch's 30-50 us per call, which evaluation pays at every step).
  return policy_trainer_->predict({raw_states}).to(torch::kCPU);
}

int BcoMethod::act_online(const envs::Env&, const envs::Observation& observation) {
  ++acted_;
  // Phase 0 acts at random; afterwards the policy acts, epsilon-greedy.
  if (iterations_ == 0 || explore_rng_.bernoulli(options_.epsilon)) {
    ++explored_;
    return explore_rng_.uniform_int(spec_.num_actions);
  }
  return static_cast<int>(
      greedy_actions(common::observation_tensor(observation, 1, spec_.observation_space, device_))
          .item<int64_t>());
}

void BcoMethod::observe_online(const OnlineTransition& t) {
  if (spec_.observation_space.dtype == envs::ObsDtype::Float32) {
    buffer_.add(t.observation.values, t.action, t.result.observation.values);
  } else {
    // Images are kept as the networks read them (CHW floats), decoded once here.
    const auto rows = [this](const envs::Observation& o) {
      const torch::Tensor x =
          common::observation_tensor(o, 1, spec_.observation_space, torch::kCPU);
      return std::vector<float>(x.data_ptr<float>(), x.data_ptr<float>() + x.numel());
    };
    buffer_.add(rows(t.observation), t.action, rows(t.result.observation));
  }
  const int64_t n = buffer_.size();
  if (n >= options_.pre_interactions &&
      (n - options_.pre_interactions) % options_.steps_per_iteration == 0)
    run_iteration();
}

void BcoMethod::run_iteration() {
  const int64_t n = buffer_.size();
  const torch::Tensor s = buffer_.states(device_), s2 = buffer_.next_states(device_),
                      a = buffer_.actions(device_);
  // f has not seen this iteration's interactions yet: its accuracy on them is a held-out one.
  if (iterations_ > 0) {
    const int64_t fresh = n - options_.steps_per_iteration;
    inverse_heldout_accuracy_ = agreement(
        inverse_trainer_->predict({s.narrow(0, fresh, n - fresh), s2.narrow(0, fresh, n - fresh)}),
        a.narrow(0, fresh, n - fresh));
  }
  const std::string at = " (iteration " + std::to_string(iterations_ + 1) + ")";
  inverse_loss_ =
      inverse_trainer_->train({s, s2}, a, options_.inverse_updates, "bco: inverse-model loss" + at);
  inverse_accuracy_ = agreement(inverse_trainer_->predict({s, s2}), a);

  labels_ = inverse_trainer_->predict({demo_states_, demo_next_states_});
  policy_loss_ = policy_trainer_->train({demo_states_}, labels_, options_.policy_updates,
                                        "bco: policy loss" + at);
  ++iterations_;

  // Diagnostics only: how often f's labels name the action the demonstrator really took.
  if (diagnostic_actions_.defined()) label_agreement_ = agreement(labels_, diagnostic_actions_);
  if (diagnostic_val_actions_.defined())
    val_label_agreement_ = agreement(inverse_trainer_->predict({val_states_, val_next_states_}),
                                     diagnostic_val_actions_);
  spdlog::debug(
      "bco: iteration {} after {} interactions: inverse loss {:.4f} accuracy {:.3f}, policy loss "
      "{:.4f}, label agreement {:.3f}",
      iterations_, n, inverse_loss_, inverse_accuracy_, policy_loss_, label_agreement_);
}

void BcoMethod::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  const torch::Tensor a = greedy_actions(common::observation_tensor(
      envs.observations(), envs.size(), spec_.observation_space, device_));
  common::copy_actions(a, actions);
}

torch::Tensor BcoMethod::demonstration_labels() const {
  return labels_.defined() ? labels_.to(torch::kCPU) : torch::Tensor();
}

std::vector<Metric> BcoMethod::metrics() const {
  return {
      {"bco_interactions", static_cast<double>(buffer_.size())},
      {"bco_iterations", static_cast<double>(iterations_)},
      {"bco_inverse_loss", inverse_loss_},
      {"bco_inverse_accuracy", inverse_accuracy_},
      {"bco_inverse_heldout_accuracy", inverse_heldout_accuracy_},
      {"bco_policy_loss", policy_loss_},
      {"bco_label_agreement", label_agreement_},
      {"bco_val_label_agreement", val_label_agreement_},
      {"bco_explore_fraction",
       acted_ > 0 ? static_cast<double>(explored_) / static_cast<double>(acted_) : kNan},
  };
}

void BcoMethod::save_checkpoint(const std::string& dir) const {
  if (iterations_ == 0) return;  // nothing learned yet
  save_bco_checkpoint((std::filesystem::path(dir) / kCheckpointFile).string(), policy_, inverse_);
}

}  // namespace ilpo::methods
