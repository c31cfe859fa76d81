#include "ilpo/methods/bc/bc_method.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include "base/input_error.h"
#include "envs/random.h"
#include "ilpo/common/device.h"
#include "ilpo/common/observation_tensor.h"
#include "ilpo/common/seeding.h"
#include "ilpo/methods/bc/bc_checkpoint.h"
#include "ilpo/methods/observation_fit.h"
#include "ilpo/seed_streams.h"

namespace ilpo::methods {
namespace {

bool has_actions(const data::Transitions& t) {
  return t.size() == 0 || (t.actions.defined() && t.actions.numel() == t.size());
}

}  // namespace

BcMethod::BcMethod(BcOptions options, envs::EnvSpec spec, data::TransitionSplit demonstrations)
    : options_(std::move(options)),
      spec_(std::move(spec)),
      demos_(std::move(demonstrations)),
      device_(common::resolve_device(options_.device)),
      train_accuracy_(std::numeric_limits<double>::quiet_NaN()),
      val_accuracy_(std::numeric_limits<double>::quiet_NaN()) {
  validate(options_);
  if (spec_.num_actions < 1) throw InputError("bc: " + spec_.name + " has no actions");
  check_observation_fit("bc", options_.net_kind, options_.normalize, spec_);
  if (!has_actions(demos_.train) || !has_actions(demos_.validation))
    throw InputError("bc: the demonstrations carry no actions, which behavioural cloning needs");
  common::set_torch_threads(options_.threads);
  common::seed_torch(options_.seed);
  BcPolicyOptions p;
  p.kind = options_.net_kind;
  p.observation_shape = common::network_observation_shape(spec_.observation_space);
  p.num_actions = spec_.num_actions;
  policy_ = BcPolicy(p);
  policy_->to(device_);
}

void BcMethod::train_offline() {
  if (trained_) throw std::logic_error("bc: train_offline called twice");
  const data::Transitions& train = demos_.train;
  if (train.size() == 0) throw InputError("bc: no training demonstrations");
  const torch::Tensor states = train.states.to(device_, torch::kFloat32);
  const torch::Tensor actions = train.actions.to(device_, torch::kInt64);
  if (options_.normalize) policy_->state_norm->fit(states);

  ClassifierTrainerOptions t;
  t.batch_size = options_.batch_size;
  t.adam = options_.adam;
  t.seed = envs::derive_seed(options_.seed, seed_streams::kBcShuffle);
  const auto policy = policy_.ptr();
  const LogitsFunction logits = [policy](const std::vector<torch::Tensor>& in) {
    return policy->forward(in[0]);
  };
  trainer_ = std::make_unique<ClassifierTrainer>(
      ClassifierNetwork{policy_->parameters(), logits, policy_->dense_layout()}, t);
  const int64_t per_epoch = trainer_->updates_per_pass(train.size());
  for (int epoch = 1; epoch <= options_.epochs; ++epoch) {
    epoch_losses_.push_back(trainer_->train({states}, actions, per_epoch,
                                            "bc: loss of epoch " + std::to_string(epoch)));
    spdlog::debug("bc: epoch {} loss {:.4f}", epoch, epoch_losses_.back());
  }
  train_accuracy_ = agreement(trainer_->predict({states}), actions);
  if (demos_.validation.size() > 0)
    val_accuracy_ =
        agreement(trainer_->predict({demos_.validation.states.to(device_, torch::kFloat32)}),
                  demos_.validation.actions.to(device_, torch::kInt64));
  spdlog::info("bc: {} epochs, train accuracy {:.3f}, validation accuracy {:.3f}", options_.epochs,
               train_accuracy_, val_accuracy_);
  trained_ = true;
}

torch::Tensor BcMethod::greedy_actions(const torch::Tensor& raw_states) {
  // After training, the trainer's prediction (the hand-written forward pass where it has one).
  if (trainer_) return trainer_->predict({raw_states}).to(torch::kCPU);
  torch::NoGradGuard no_grad;
  return policy_->forward(raw_states).argmax(1).to(torch::kCPU);
}

int BcMethod::act_online(const envs::Env&, const envs::Observation& observation) {
  return static_cast<int>(
      greedy_actions(common::observation_tensor(observation, 1, spec_.observation_space, device_))
          .item<int64_t>());
}

void BcMethod::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  const torch::Tensor a = greedy_actions(common::observation_tensor(
      envs.observations(), envs.size(), spec_.observation_space, device_));
  common::copy_actions(a, actions);
}

std::vector<Metric> BcMethod::metrics() const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {{"bc_epochs", static_cast<double>(epoch_losses_.size())},
          {"bc_train_loss", epoch_losses_.empty() ? nan : epoch_losses_.back()},
          {"bc_train_accuracy", train_accuracy_},
          {"bc_val_accuracy", val_accuracy_}};
}

void BcMethod::save_checkpoint(const std::string& dir) const {
  if (!trained_) return;
  save_bc_checkpoint((std::filesystem::path(dir) / kCheckpointFile).string(), policy_);
}

}  // namespace ilpo::methods
