#include "ilpo/methods/lapo/lapo_method.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <numeric>

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include "base/input_error.h"
#include "ilpo/common/device.h"
#include "ilpo/common/observation_tensor.h"
#include "ilpo/common/seeding.h"
#include "ilpo/methods/divergence.h"
#include "ilpo/methods/lapo/lapo_checkpoint.h"
#include "ilpo/methods/observation_fit.h"
#include "ilpo/seed_streams.h"

namespace ilpo::methods {
namespace {

constexpr double kLapoNan = std::numeric_limits<double>::quiet_NaN();
constexpr size_t kLapoLossWindow = 50;         // decoder loss column: mean of the latest steps
constexpr int64_t kLapoDiagnosticRows = 2048;  // rows of the diagnostic accuracy columns

int64_t lapo_state_dim(const envs::EnvSpec& spec) {
  const auto shape = common::network_observation_shape(spec.observation_space);
  if (shape.size() != 1) throw InputError("lapo: only vector observations are supported");
  return shape[0];
}

/// The networks' options, from the method's (built at construction, written with the checkpoint).
LapoNetworkOptions network_options(const LapoOptions& o, int64_t state_dim, int64_t num_actions) {
  LapoNetworkOptions n;
  n.state_dim = state_dim;
  n.num_actions = num_actions;
  n.hidden = o.hidden;
  n.decoder_hidden1 = o.decoder_hidden1;
  n.decoder_hidden2 = o.decoder_hidden2;
  n.decoder_reads_state = o.decoder_reads_state;
  n.leak = o.leak;
  n.quantizer.dim = o.latent_dim;
  n.quantizer.num_codebooks = o.num_codebooks;
  n.quantizer.codebook_size = o.codebook_size;
  n.quantizer.commitment_cost = o.commitment_cost;
  n.quantizer.ema = o.ema;
  n.quantizer.ema_decay = o.ema_decay;
  return n;
}

}  // namespace

LapoMethod::LapoMethod(LapoOptions options, envs::EnvSpec spec,
                       data::TransitionSplit demonstrations)
    : options_(std::move(options)),
      spec_(std::move(spec)),
      device_(common::resolve_device(options_.device)),
      stage1_rng_(envs::derive_seed(options_.seed, seed_streams::kLapoStage1Shuffle)),
      policy_rng_(envs::derive_seed(options_.seed, seed_streams::kLapoPolicyShuffle)),
      explore_rng_(envs::derive_seed(options_.seed, seed_streams::kLapoExplore)),
      decoder_rng_(envs::derive_seed(options_.seed, seed_streams::kLapoDecoderSample)),
      summary_{kLapoNan, kLapoNan, kLapoNan, kLapoNan, kLapoNan, kLapoNan, kLapoNan} {
  validate(options_);
  if (spec_.num_actions < 1) throw InputError("lapo: " + spec_.name + " has no actions");
  check_observation_fit("lapo", options_.net_kind, options_.normalize, spec_);
  state_dim_ = lapo_state_dim(spec_);
  if (demonstrations.train.size() == 0) throw InputError("lapo: no training demonstrations");
  common::set_torch_threads(options_.threads);
  common::seed_torch(options_.seed);

  // States only; the actions go to the diagnostics, out of reach of the training code.
  demo_states_ = demonstrations.train.states.to(device_, torch::kFloat32);
  demo_next_states_ = demonstrations.train.next_states.to(device_, torch::kFloat32);
  if (demonstrations.validation.size() > 0) {
    val_states_ = demonstrations.validation.states.to(device_, torch::kFloat32);
    val_next_states_ = demonstrations.validation.next_states.to(device_, torch::kFloat32);
  }
  const data::Transitions& diag =
      demonstrations.validation.size() > 0 ? demonstrations.validation : demonstrations.train;
  if (diag.actions.defined() && diag.actions.numel() == diag.size()) {
    const int64_t rows = std::min<int64_t>(diag.size(), kLapoDiagnosticRows);
    diagnostic_states_ = diag.states.narrow(0, 0, rows).to(device_, torch::kFloat32);
    diagnostic_next_states_ = diag.next_states.narrow(0, 0, rows).to(device_, torch::kFloat32);
    diagnostic_actions_ = diag.actions.narrow(0, 0, rows).to(device_, torch::kInt64);
  }

  const LapoNetworkOptions n = network_options(options_, state_dim_, spec_.num_actions);
  inverse_ = LapoInverseModel(n);
  forward_ = LapoForwardModel(n);
  policy_ = LapoLatentPolicy(n);
  decoder_ = LapoDecoder(n);
  inverse_->to(device_);
  forward_->to(device_);
  policy_->to(device_);
  decoder_->to(device_);
  if (options_.normalize) {
    const torch::Tensor all = torch::cat({demo_states_, demo_next_states_}, 0);
    inverse_->state_norm->fit(all);
    forward_->state_norm->fit(demo_states_);
    forward_->delta_norm->fit(demo_next_states_ - demo_states_);
    policy_->state_norm->fit(demo_states_);
    decoder_->state_norm->fit(demo_states_);
  }

  std::vector<torch::Tensor> stage1 = inverse_->parameters();
  for (const auto& p : forward_->parameters()) stage1.push_back(p);
  stage1_optimizer_ = std::make_unique<common::FlatAdam>(stage1, options_.adam);
  policy_optimizer_ =
      std::make_unique<common::FlatAdam>(policy_->parameters(), options_.policy_adam);
  decoder_optimizer_ =
      std::make_unique<common::FlatAdam>(decoder_->parameters(), options_.decoder_adam);
}

std::vector<int64_t> LapoMethod::permutation(int64_t n, envs::Rng& rng) {
  std::vector<int64_t> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), int64_t{0});
  for (int64_t i = n - 1; i > 0; --i)
    std::swap(order[static_cast<size_t>(i)],
              order[static_cast<size_t>(rng.uniform_int(static_cast<int>(i + 1)))]);
  return order;
}

void LapoMethod::train_offline() {
  train_stage1();
  train_latent_policy();
  trained_ = true;
}

void LapoMethod::train_stage1() {
  inverse_->train();
  forward_->train();
  const int64_t n = demo_states_.size(0), batch = std::min(options_.batch_size, n);
  std::vector<torch::Tensor> params = inverse_->parameters();
  for (const auto& p : forward_->parameters()) params.push_back(p);
  for (int64_t epoch = 0; epoch < options_.stage1_epochs; ++epoch) {
    const std::vector<int64_t> order = permutation(n, stage1_rng_);
    const torch::Tensor index = torch::tensor(order, torch::dtype(torch::kInt64)).to(device_);
    torch::Tensor state_sum = torch::zeros({}, demo_states_.options()),
                  commit_sum = torch::zeros({}, demo_states_.options());
    const int64_t steps = n / batch;
    for (int64_t k = 0; k < steps; ++k) {
      const torch::Tensor rows = index.narrow(0, k * batch, batch);
      const torch::Tensor s = demo_states_.index_select(0, rows),
                          s2 = demo_next_states_.index_select(0, rows);
      const InverseOutput z = inverse_->forward(s, s2);
      const torch::Tensor state_loss =
          torch::mse_loss(forward_->forward(s, z.quantized.quantized), forward_->target(s, s2));
      const torch::Tensor loss =
          state_loss + z.quantized.commitment_loss + z.quantized.codebook_loss;
      stage1_optimizer_->zero_grad();
      loss.backward();
      if (options_.grad_clip > 0.0) torch::nn::utils::clip_grad_norm_(params, options_.grad_clip);
      stage1_optimizer_->step();
      state_sum += state_loss.detach();
      commit_sum += z.quantized.commitment_loss.detach();
    }
    const double mean =
        steps > 0 ? state_sum.item<double>() / static_cast<double>(steps) : kLapoNan;
    require_finite(mean, "lapo: stage-1 next-state loss (epoch " + std::to_string(epoch + 1) + ")");
    stage1_history_.push_back(mean);
    summary_.next_state_loss = mean;
    summary_.commitment_loss =
        steps > 0 ? commit_sum.item<double>() / static_cast<double>(steps) : kLapoNan;
    spdlog::debug("lapo: stage-1 epoch {} next-state loss {:.5f}", epoch + 1, mean);
  }
  inverse_->eval();
  forward_->eval();
  if (val_states_.defined())
    summary_.val_next_state_loss = next_state_loss(val_states_, val_next_states_);
  torch::NoGradGuard no_grad;
  const CodeUsage usage = code_usage(
      inverse_->forward(demo_states_, demo_next_states_).quantized.indices, options_.codebook_size);
  summary_.perplexity = usage.perplexity;
  summary_.distinct_codes = static_cast<double>(usage.distinct);
}

double LapoMethod::next_state_loss(const torch::Tensor& raw_states,
                                   const torch::Tensor& raw_next_states) {
  torch::NoGradGuard no_grad;
  const bool was_training = inverse_->is_training();
  inverse_->eval();  // no EMA update
  const torch::Tensor s = raw_states.to(device_, torch::kFloat32),
                      s2 = raw_next_states.to(device_, torch::kFloat32);
  const torch::Tensor z = inverse_->forward(s, s2).quantized.quantized;
  const double loss =
      torch::mse_loss(forward_->forward(s, z), forward_->target(s, s2)).item<double>();
  inverse_->train(was_training);
  return loss;
}

torch::Tensor LapoMethod::target_latents(const torch::Tensor& raw_states,
                                         const torch::Tensor& raw_next_states) {
  torch::NoGradGuard no_grad;
  const InverseOutput z = inverse_->forward(raw_states, raw_next_states);
  return options_.quantized_latents ? z.quantized.quantized : z.continuous;
}

void LapoMethod::train_latent_policy() {
  const torch::Tensor targets = target_latents(demo_states_, demo_next_states_);
  const int64_t n = demo_states_.size(0), batch = std::min(options_.batch_size, n);
  for (int64_t epoch = 0; epoch < options_.policy_epochs; ++epoch) {
    const torch::Tensor index =
        torch::tensor(permutation(n, policy_rng_), torch::dtype(torch::kInt64)).to(device_);
    torch::Tensor sum = torch::zeros({}, demo_states_.options());
    const int64_t steps = n / batch;
    for (int64_t k = 0; k < steps; ++k) {
      const torch::Tensor rows = index.narrow(0, k * batch, batch);
      const torch::Tensor loss = torch::mse_loss(
          policy_->forward(demo_states_.index_select(0, rows)), targets.index_select(0, rows));
      policy_optimizer_->zero_grad();
      loss.backward();
      policy_optimizer_->step();
      sum += loss.detach();
    }
    const double mean = steps > 0 ? sum.item<double>() / static_cast<double>(steps) : kLapoNan;
    require_finite(mean, "lapo: latent policy loss (epoch " + std::to_string(epoch + 1) + ")");
    summary_.policy_loss = mean;
  }
  if (val_states_.defined()) {
    torch::NoGradGuard no_grad;
    summary_.val_policy_loss = torch::mse_loss(policy_->forward(val_states_),
                                               target_latents(val_states_, val_next_states_))
                                   .item<double>();
  }
}

void LapoMethod::require_trained(const char* what) const {
  if (!trained_) throw std::logic_error(std::string("lapo: ") + what + " before train_offline");
}

torch::Tensor LapoMethod::greedy_actions(const torch::Tensor& raw_states) {
  torch::NoGradGuard no_grad;
  return decoder_->forward(policy_->forward(raw_states), raw_states).argmax(1).to(torch::kCPU);
}

int LapoMethod::act_online(const envs::Env&, const envs::Observation& observation) {
  require_trained("act_online");
  ++acted_;
  if (explore_rng_.bernoulli(options_.epsilon)) {
    ++explored_;
    return explore_rng_.uniform_int(spec_.num_actions);
  }
  return static_cast<int>(
      greedy_actions(common::observation_tensor(observation, 1, spec_.observation_space, device_))
          .item<int64_t>());
}

void LapoMethod::observe_online(const OnlineTransition& t) {
  require_trained("observe_online");
  const torch::Tensor s =
      common::observation_tensor(t.observation, 1, spec_.observation_space, device_);
  const torch::Tensor s2 =
      common::observation_tensor(t.result.observation, 1, spec_.observation_space, device_);
  const torch::Tensor z = target_latents(s, s2).to(torch::kCPU).contiguous();
  const torch::Tensor s_cpu = s.to(torch::kCPU).contiguous();
  buffer_states_.insert(buffer_states_.end(), s_cpu.data_ptr<float>(),
                        s_cpu.data_ptr<float>() + state_dim_);
  buffer_latents_.insert(buffer_latents_.end(), z.data_ptr<float>(),
                         z.data_ptr<float>() + options_.latent_dim);
  actions_.push_back(t.action);
  order_.push_back(static_cast<int64_t>(order_.size()));
  if (buffer_size() < options_.decoder_batch_size) return;
  for (int64_t u = 0; u < options_.decoder_updates; ++u) decoder_step();
}

void LapoMethod::decoder_step() {
  // decoder_batch_size rows uniformly without replacement: a partial Fisher-Yates shuffle.
  const int64_t n = buffer_size(), b = options_.decoder_batch_size;
  std::vector<int64_t> rows(static_cast<size_t>(b));
  for (int64_t i = 0; i < b; ++i) {
    const int64_t j = i + decoder_rng_.uniform_int(static_cast<int>(n - i));
    std::swap(order_[static_cast<size_t>(i)], order_[static_cast<size_t>(j)]);
    rows[static_cast<size_t>(i)] = order_[static_cast<size_t>(i)];
  }
  std::vector<float> s(static_cast<size_t>(b * state_dim_)),
      z(static_cast<size_t>(b * options_.latent_dim));
  std::vector<int64_t> a(static_cast<size_t>(b));
  for (int64_t i = 0; i < b; ++i) {
    const auto r = static_cast<size_t>(rows[static_cast<size_t>(i)]);
    std::copy_n(buffer_states_.begin() + static_cast<std::ptrdiff_t>(r * state_dim_), state_dim_,
                s.begin() + i * state_dim_);
    std::copy_n(buffer_latents_.begin() + static_cast<std::ptrdiff_t>(r * options_.latent_dim),
                options_.latent_dim, z.begin() + i * options_.latent_dim);
    a[static_cast<size_t>(i)] = actions_[r];
  }
  const torch::Tensor st = torch::from_blob(s.data(), {b, state_dim_}).to(device_);
  const torch::Tensor zt = torch::from_blob(z.data(), {b, options_.latent_dim}).to(device_);
  const torch::Tensor at = torch::from_blob(a.data(), {b}, torch::kInt64).to(device_);
  const torch::Tensor loss = torch::cross_entropy_loss(decoder_->forward(zt, st), at);
  decoder_optimizer_->zero_grad();
  loss.backward();
  decoder_optimizer_->step();
  const double value = loss.item<double>();
  require_finite(value, "lapo: decoder loss (update " + std::to_string(decoder_updates_ + 1) + ")");
  ++decoder_updates_;
  recent_decoder_losses_.push_back(value);
  if (recent_decoder_losses_.size() > kLapoLossWindow) recent_decoder_losses_.pop_front();
}

void LapoMethod::act_greedy(envs::VectorEnv& envs, std::vector<int>& actions) {
  require_trained("act_greedy");
  const torch::Tensor a = greedy_actions(common::observation_tensor(
      envs.observations(), envs.size(), spec_.observation_space, device_));
  common::copy_actions(a, actions);
}

std::vector<Metric> LapoMethod::metrics() const {
  double decoder_loss = kLapoNan;
  if (!recent_decoder_losses_.empty()) {
    decoder_loss = 0.0;
    for (double l : recent_decoder_losses_) decoder_loss += l;
    decoder_loss /= static_cast<double>(recent_decoder_losses_.size());
  }
  // Diagnostics only (never used for training): how often the decoder names the demonstrator's
  // true action, from the inverse model's latent of the demonstration transition and from the
  // latent policy's latent.
  double decoder_accuracy = kLapoNan, policy_accuracy = kLapoNan;
  if (trained_ && diagnostic_actions_.defined() && decoder_updates_ > 0) {
    torch::NoGradGuard no_grad;
    const auto decoder = decoder_.ptr();
    const auto inverse = inverse_.ptr();
    const auto policy = policy_.ptr();
    const InverseOutput z = inverse->forward(diagnostic_states_, diagnostic_next_states_);
    const torch::Tensor latents = options_.quantized_latents ? z.quantized.quantized : z.continuous;
    const auto accuracy = [&](const torch::Tensor& zs) {
      return decoder->forward(zs, diagnostic_states_)
          .argmax(1)
          .eq(diagnostic_actions_)
          .to(torch::kFloat64)
          .mean()
          .item<double>();
    };
    decoder_accuracy = accuracy(latents);
    policy_accuracy = accuracy(policy->forward(diagnostic_states_));
  }
  return {
      {"lapo_stage1_next_state_loss", summary_.next_state_loss},
      {"lapo_stage1_val_next_state_loss", summary_.val_next_state_loss},
      {"lapo_stage1_commitment_loss", summary_.commitment_loss},
      {"lapo_code_perplexity", summary_.perplexity},
      {"lapo_distinct_codes", summary_.distinct_codes},
      {"lapo_policy_loss", summary_.policy_loss},
      {"lapo_val_policy_loss", summary_.val_policy_loss},
      {"lapo_decoder_buffer", static_cast<double>(buffer_size())},
      {"lapo_decoder_updates", static_cast<double>(decoder_updates_)},
      {"lapo_decoder_loss", decoder_loss},
      {"lapo_decoder_demo_accuracy", decoder_accuracy},
      {"lapo_policy_demo_accuracy", policy_accuracy},
      {"lapo_explore_fraction",
       acted_ > 0 ? static_cast<double>(explored_) / static_cast<double>(acted_) : kLapoNan},
  };
}

void LapoMethod::save_checkpoint(const std::string& dir) const {
  if (!trained_) return;
  save_lapo_checkpoint((std::filesystem::path(dir) / kCheckpointFile).string(),
                       network_options(options_, state_dim_, spec_.num_actions),
                       {inverse_, forward_, policy_, decoder_});
}

}  // namespace ilpo::methods
