#include "ilpo/ensemble/step1_ensemble_trainer.h"

#include <chrono>
#include <cmath>
#include <numeric>

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include "base/input_error.h"
#include "envs/random.h"
#include "ilpo/common/allocation_policy.h"

namespace ilpo::ensemble {

Step1EnsembleTrainer::Step1EnsembleTrainer(std::vector<nets::LatentModel> models,
                                           methods::Step1Options options,
                                           std::vector<uint64_t> shuffle_seeds)
    : models_(std::move(models)), options_(options), shuffle_seeds_(std::move(shuffle_seeds)) {
  if (options_.epochs < 0) throw InputError("ensemble step 1: epochs must be >= 0");
  if (options_.batch_size < 1) throw InputError("ensemble step 1: batch_size must be >= 1");
  if (models_.size() != shuffle_seeds_.size())
    throw InputError("ensemble step 1: " + std::to_string(models_.size()) + " models but " +
                     std::to_string(shuffle_seeds_.size()) + " shuffle seeds");
  common::keep_freed_memory_mapped();
  stacked_ = std::make_unique<StackedLatentModel>(models_);
  optimizer_ = std::make_unique<common::FlatAdam>(stacked_->parameters(), options_.adam);
  // At CPU sizes the hand-written pass per copy beats one batched autograd pass over all of them
  // (docs/performance.md); the batched pass stays for other devices and models.
  kernel_supported_ = options_.fused_mlp_kernel && methods::MlpStep1Kernel::supports_stacked(
                                                       stacked_->options(), stacked_->parameters());
  history_.resize(models_.size());
  divergence_.resize(models_.size());
}

StackedStep1Losses Step1EnsembleTrainer::step(const torch::Tensor& model_states,
                                              const torch::Tensor& model_deltas) {
  if (kernel_supported_ && model_states.is_cpu() && model_states.dim() == 3) {
    const int64_t k = copies(), batch = model_states.size(1);
    if (kernels_.empty() || kernel_batch_ != batch) {
      kernels_.clear();
      for (int64_t c = 0; c < k; ++c)
        kernels_.emplace_back(*models_[static_cast<size_t>(c)], stacked_->parameters(), c, batch);
      kernel_batch_ = batch;
    }
    const torch::Tensor states = model_states.contiguous(), deltas = model_deltas.contiguous();
    std::vector<double> l_min(static_cast<size_t>(k)), l_exp(static_cast<size_t>(k));
    for (int64_t c = 0; c < k; ++c) {
      const methods::Step1LossValues v = kernels_[static_cast<size_t>(c)].run(states[c], deltas[c]);
      l_min[static_cast<size_t>(c)] = v.l_min;
      l_exp[static_cast<size_t>(c)] = v.l_exp;
    }
    optimizer_->step();  // the kernels overwrote every gradient slice: no zero_grad needed
    ++steps_;
    return {torch::tensor(l_min), torch::tensor(l_exp)};
  }
  const StackedOutput out = stacked_->forward(model_states);
  const StackedStep1Losses losses =
      stacked_step1_losses(out.deltas.flatten(3), out.logits, model_deltas.flatten(2));
  optimizer_->zero_grad();
  // Seeds are independent, so the gradient of each copy's own loss is that copy's slice of the
  // gradient of the sum: seeding backward with ones is K separate backward passes in one.
  const torch::Tensor ones = torch::ones_like(losses.l_min);
  torch::autograd::backward({losses.l_min, losses.l_exp}, {ones, ones});
  optimizer_->step();
  ++steps_;
  return {losses.l_min.detach(), losses.l_exp.detach()};
}

void Step1EnsembleTrainer::write_back() {
  for (int64_t k = 0; k < copies(); ++k) stacked_->copy_to(k, *models_[static_cast<size_t>(k)]);
}

std::vector<methods::Step1Summary> Step1EnsembleTrainer::fit(
    const data::Transitions& train, const data::Transitions& validation,
    const EnsembleEpochCallback& on_epoch) {
  const int64_t n = train.size(), batch = options_.batch_size, k = copies();
  if (n < batch)
    throw InputError("ensemble step 1: " + std::to_string(n) +
                     " training transitions, fewer than one batch (" + std::to_string(batch) + ")");
  if (options_.normalize) {
    torch::NoGradGuard no_grad;
    for (auto& model : models_)
      model->fit_normalization(train.states, train.next_states - train.states);
  }
  // Every copy has the same standardisers, so copy 0's coordinates are every copy's.
  nets::LatentModelImpl& first = *models_.front();
  const methods::ModelBatch data = methods::to_model_coordinates(first, train);
  methods::ModelBatch val;
  if (validation.size() > 0) val = methods::to_model_coordinates(first, validation);
  const torch::Device device = data.states.device();
  const int64_t row = data.states[0].numel();

  std::vector<envs::Rng> rngs;
  for (uint64_t seed : shuffle_seeds_) rngs.emplace_back(seed);
  std::vector<std::vector<int64_t>> orders(static_cast<size_t>(k),
                                           std::vector<int64_t>(static_cast<size_t>(n)));
  for (auto& order : orders) std::iota(order.begin(), order.end(), int64_t{0});
  const int64_t batches = n / batch;
  for (auto& model : models_) model->train();
  std::vector<torch::Tensor> perms(static_cast<size_t>(k));
  for (int epoch = 1; epoch <= options_.epochs; ++epoch) {
    const auto start = std::chrono::steady_clock::now();
    for (int64_t c = 0; c < k; ++c) {
      auto& order = orders[static_cast<size_t>(c)];
      auto& rng = rngs[static_cast<size_t>(c)];
      for (int64_t i = n - 1; i > 0; --i)  // the same Fisher-Yates as Step1Trainer::fit
        std::swap(order[i], order[rng.uniform_int(static_cast<int>(i + 1))]);
      perms[static_cast<size_t>(c)] = torch::from_blob(order.data(), {n}, torch::kInt64);
    }
    const torch::Tensor perm = torch::stack(perms).view({k * n}).to(device);
    // One gather per epoch, laid out batch-major (batches x K x B x row) so that every step
    // reads one contiguous K x B block.
    const auto layout = [&](const torch::Tensor& rows) {
      return rows.reshape({n, row})
          .index_select(0, perm)
          .view({k, n, row})
          .narrow(1, 0, batches * batch)
          .reshape({k, batches, batch, row})
          .permute({1, 0, 2, 3})
          .contiguous();
    };
    const torch::Tensor states = layout(data.states), deltas = layout(data.deltas);
    std::vector<torch::Tensor> batch_min, batch_exp;  // summed once per epoch: no per-step sync
    batch_min.reserve(static_cast<size_t>(batches));
    batch_exp.reserve(static_cast<size_t>(batches));
    for (int64_t b = 0; b < batches; ++b) {
      const StackedStep1Losses losses = step(states[b], deltas[b]);
      batch_min.push_back(losses.l_min);
      batch_exp.push_back(losses.l_exp);
    }
    const torch::Tensor l_min = (torch::stack(batch_min).sum(0) / static_cast<double>(batches))
                                    .to(torch::kCPU, torch::kFloat64);
    const torch::Tensor l_exp = (torch::stack(batch_exp).sum(0) / static_cast<double>(batches))
                                    .to(torch::kCPU, torch::kFloat64);
    write_back();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double mean_min = 0.0, mean_val = 0.0;
    for (int64_t c = 0; c < k; ++c) {
      methods::Step1EpochStats stats;
      stats.epoch = epoch;
      stats.steps = steps_;
      stats.l_min = l_min[c].item<double>();
      stats.l_exp = l_exp[c].item<double>();
      if (val.states.defined()) {
        const methods::Step1LossValues v = methods::evaluate_step1_losses(
            *models_[static_cast<size_t>(c)], val.states, val.deltas, options_.eval_batch_size);
        stats.val_l_min = v.l_min;
        stats.val_l_exp = v.l_exp;
      }
      stats.seconds = seconds;
      auto& diverged = divergence_[static_cast<size_t>(c)];
      // The checks Step1Trainer makes (there a methods::DivergenceError), kept per seed here.
      const bool finite = std::isfinite(stats.l_min) && std::isfinite(stats.l_exp) &&
                          (!val.states.defined() || std::isfinite(stats.val_l_min));
      if (diverged.empty() && !finite)
        diverged = "ILPO step 1 losses are not finite at epoch " + std::to_string(epoch) +
                   " (L_min " + std::to_string(stats.l_min) + ", L_exp " +
                   std::to_string(stats.l_exp) + ", val L_min " + std::to_string(stats.val_l_min) +
                   ")";
      mean_min += stats.l_min / static_cast<double>(k);
      mean_val += stats.val_l_min / static_cast<double>(k);
      history_[static_cast<size_t>(c)].push_back(stats);
      if (on_epoch) on_epoch(c, stats);
    }
    spdlog::info(
        "ilpo step 1 ensemble of {}: epoch {}/{} mean L_min {:.5f} mean val L_min {:.5f} ({:.1f} "
        "s)",
        k, epoch, options_.epochs, mean_min, mean_val, seconds);
  }
  write_back();
  std::vector<methods::Step1Summary> summaries(static_cast<size_t>(k));
  for (int64_t c = 0; c < k; ++c) {
    auto& model = models_[static_cast<size_t>(c)];
    model->eval();
    methods::Step1Summary& s = summaries[static_cast<size_t>(c)];
    s.epochs = options_.epochs;
    s.steps = steps_;
    s.batch_size = batch;
    s.adam = options_.adam;
    s.normalize = options_.normalize;
    const auto& h = history_[static_cast<size_t>(c)];
    if (!h.empty()) {
      s.l_min = h.back().l_min;
      s.l_exp = h.back().l_exp;
      s.val_l_min = h.back().val_l_min;
      s.val_l_exp = h.back().val_l_exp;
    } else if (val.states.defined()) {
      const methods::Step1LossValues v =
          methods::evaluate_step1_losses(*model, val.states, val.deltas, options_.eval_batch_size);
      s.val_l_min = v.l_min;
      s.val_l_exp = v.l_exp;
    }
  }
  return summaries;
}

}  // namespace ilpo::ensemble
