#include "ilpo/methods/ilpo/step1_trainer.h"

#include <chrono>
#include <numeric>

#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include "envs/random.h"
#include "ilpo/methods/divergence.h"

namespace ilpo::methods {

namespace {

// L_min and L_exp as one autograd node: the dozen-odd elementwise nodes they would otherwise
// make cost more than the arithmetic at CartPole sizes. Inputs: G's deltas B x Z x F, π's logits
// B x Z, the target Δ B x F. L_exp's gradient stops at the deltas (stopgrad(G)), L_min's never
// reaches the logits.
struct Step1LossFunction : public torch::autograd::Function<Step1LossFunction> {
  static torch::autograd::variable_list forward(torch::autograd::AutogradContext* ctx,
                                                const torch::Tensor& deltas,
                                                const torch::Tensor& logits,
                                                const torch::Tensor& target) {
    const double batch = static_cast<double>(deltas.size(0));
    const torch::Tensor diff = deltas - target.unsqueeze(1);
    const auto [best, index] = diff.square().sum(-1).min(1);
    const torch::Tensor p = torch::softmax(logits, 1);
    const torch::Tensor residual = torch::bmm(p.unsqueeze(1), deltas).squeeze(1) - target;
    ctx->save_for_backward({diff, index, p, residual, deltas});
    return {best.mean(), residual.square().sum().div_(batch)};
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor &diff = saved[0], &index = saved[1], &p = saved[2], &residual = saved[3],
                        &deltas = saved[4];
    const double batch = static_cast<double>(diff.size(0));
    torch::Tensor grad_deltas, grad_logits;
    if (grads[0].defined()) {
      // d/dG_z of (1/B) Σ_b ||G_{b,z*} - Δ_b||², only at each row's winning latent z*.
      const torch::Tensor weight = torch::zeros({diff.size(0), diff.size(1)}, diff.options())
                                       .scatter_(1, index.unsqueeze(1), 2.0 / batch);
      grad_deltas = diff * (weight * grads[0]).unsqueeze(-1);
    }
    if (grads[1].defined()) {
      // d/dp_z = (2/B) <G_z, residual>, then through the softmax.
      const torch::Tensor grad_p =
          torch::bmm(deltas, residual.unsqueeze(2)).squeeze(2).mul_(grads[1] * (2.0 / batch));
      grad_logits = torch::_softmax_backward_data(grad_p, p, 1, p.scalar_type());
    }
    return {grad_deltas, grad_logits, torch::Tensor()};
  }
};

}  // namespace

Step1Losses step1_losses(const nets::LatentModelOutput& out, const torch::Tensor& model_deltas) {
  const auto losses =
      Step1LossFunction::apply(out.deltas.flatten(2), out.logits, model_deltas.flatten(1));
  return {losses[0], losses[1]};
}

Step1Losses step1_losses(nets::LatentModelImpl& model, const torch::Tensor& model_states,
                         const torch::Tensor& model_deltas) {
  return step1_losses(model.forward(model_states), model_deltas);
}

Step1Losses step1_losses_winners_only(nets::LatentModelImpl& model,
                                      const torch::Tensor& model_states,
                                      const torch::Tensor& model_deltas) {
  const nets::EncoderFeatures features = model.encoder->forward_features(model_states);
  const torch::Tensor target = model_deltas.flatten(1);
  const double batch = static_cast<double>(target.size(0));
  torch::Tensor all;  // B x Z x F, values only
  {
    torch::NoGradGuard no_grad;
    all = model.generator->forward(features.embedding, features.levels).flatten(2);
  }
  const torch::Tensor winner = (all - target.unsqueeze(1)).square().sum(-1).argmin(1, true);
  const torch::Tensor g = model.generator->decode(features.embedding, winner, features.levels);
  const torch::Tensor l_min = (g.flatten(2).squeeze(1) - target).square().sum() / batch;
  const torch::Tensor p = torch::softmax(model.policy(features.embedding), 1);
  const torch::Tensor residual = torch::bmm(p.unsqueeze(1), all).squeeze(1) - target;
  return {l_min, residual.square().sum() / batch};
}

Step1LossValues evaluate_step1_losses(nets::LatentModelImpl& model,
                                      const torch::Tensor& model_states,
                                      const torch::Tensor& model_deltas, int64_t chunk) {
  torch::NoGradGuard no_grad;
  const int64_t n = model_states.size(0);
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (n == 0) return {nan, nan};
  double total_min = 0.0, total_exp = 0.0;
  for (int64_t begin = 0; begin < n; begin += chunk) {
    const int64_t len = std::min(chunk, n - begin);
    const nets::LatentModelOutput out = model.forward(model_states.narrow(0, begin, len));
    const torch::Tensor g = out.deltas.flatten(2);
    const torch::Tensor d = model_deltas.narrow(0, begin, len).flatten(1);
    total_min += (g - d.unsqueeze(1)).square().sum(-1).amin(1).sum().item<double>();
    const torch::Tensor expected =
        torch::bmm(torch::softmax(out.logits, 1).unsqueeze(1), g).squeeze(1);
    total_exp += (expected - d).square().sum().item<double>();
  }
  return {total_min / static_cast<double>(n), total_exp / static_cast<double>(n)};
}

double evaluate_l_min(nets::LatentModelImpl& model, const torch::Tensor& model_states,
                      const torch::Tensor& model_deltas, int64_t chunk) {
  return evaluate_step1_losses(model, model_states, model_deltas, chunk).l_min;
}

ModelBatch to_model_coordinates(nets::LatentModelImpl& model, const data::Transitions& raw) {
  torch::NoGradGuard no_grad;
  const torch::Device device = model.state_norm->mean().device();
  const torch::Tensor s = raw.states.to(device, torch::kFloat32);
  const torch::Tensor s2 = raw.next_states.to(device, torch::kFloat32);
  return {model.to_model_states(s), model.to_model_deltas(s2 - s)};
}

Step1Trainer::Step1Trainer(nets::LatentModel model, Step1Options options)
    : model_(std::move(model)), options_(options) {
  if (options_.epochs < 0) throw InputError("step 1: epochs must be >= 0");
  if (options_.batch_size < 1) throw InputError("step 1: batch_size must be >= 1");
  optimizer_ = std::make_unique<common::FlatAdam>(model_->parameters(), options_.adam);
  // After FlatAdam: it gives every parameter its gradient buffer, which the kernel writes into.
  kernel_supported_ = options_.fused_mlp_kernel && MlpStep1Kernel::supports(*model_);
}

Step1Losses Step1Trainer::step(const torch::Tensor& model_states,
                               const torch::Tensor& model_deltas) {
  if (kernel_supported_ && model_states.is_cpu() && model_states.dim() == 2) {
    const int64_t batch = model_states.size(0);
    if (!kernel_ || kernel_->batch() != batch)
      kernel_ = std::make_unique<MlpStep1Kernel>(*model_, batch);
    const Step1LossValues values =
        kernel_->run(model_states.contiguous(), model_deltas.contiguous());
    optimizer_->step();  // the kernel overwrote every gradient: no zero_grad needed
    ++steps_;
    return {torch::scalar_tensor(values.l_min, torch::kFloat64),
            torch::scalar_tensor(values.l_exp, torch::kFloat64)};
  }
  // The conv generator's B x Z decode dominates a step: back-propagate through the winners only.
  // MLPs on the CPU take the kernel above, which does the same by hand.
  const bool winners_only =
      options_.winners_only_backward && model_->options().kind == nets::NetKind::Conv;
  Step1Losses losses = winners_only ? step1_losses_winners_only(*model_, model_states, model_deltas)
                                    : step1_losses(*model_, model_states, model_deltas);
  optimizer_->zero_grad();
  torch::autograd::backward({losses.l_min, losses.l_exp});
  optimizer_->step();
  ++steps_;
  return {losses.l_min.detach(), losses.l_exp.detach()};
}

Step1Summary Step1Trainer::fit(const data::Transitions& train, const data::Transitions& validation,
                               const Step1EpochCallback& on_epoch) {
  const int64_t n = train.size(), batch = options_.batch_size;
  if (n < batch)
    throw InputError("step 1: " + std::to_string(n) +
                     " training transitions, fewer than one batch (" + std::to_string(batch) + ")");
  if (options_.normalize) {
    torch::NoGradGuard no_grad;
    model_->fit_normalization(train.states, train.next_states - train.states);
  }
  const ModelBatch data = to_model_coordinates(*model_, train);
  ModelBatch val;
  if (validation.size() > 0) val = to_model_coordinates(*model_, validation);
  const torch::Device device = data.states.device();

  envs::Rng rng(options_.seed);
  std::vector<int64_t> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), int64_t{0});
  const int64_t batches = n / batch;
  model_->train();
  for (int epoch = 1; epoch <= options_.epochs; ++epoch) {
    const auto start = std::chrono::steady_clock::now();
    for (int64_t i = n - 1; i > 0; --i)  // Fisher-Yates with the project's portable RNG
      std::swap(order[i], order[rng.uniform_int(static_cast<int>(i + 1))]);
    const torch::Tensor perm = torch::from_blob(order.data(), {n}, torch::kInt64)
                                   .to(device, /*non_blocking=*/false, /*copy=*/true);
    // Shuffle the whole epoch once; each batch is then a contiguous slice, not a gather.
    const torch::Tensor states = data.states.index_select(0, perm);
    const torch::Tensor deltas = data.deltas.index_select(0, perm);
    std::vector<torch::Tensor> batch_min, batch_exp;  // summed once per epoch: no per-step sync
    batch_min.reserve(static_cast<size_t>(batches));
    batch_exp.reserve(static_cast<size_t>(batches));
    for (int64_t b = 0; b < batches; ++b) {
      const Step1Losses losses =
          step(states.narrow(0, b * batch, batch), deltas.narrow(0, b * batch, batch));
      batch_min.push_back(losses.l_min);
      batch_exp.push_back(losses.l_exp);
    }
    finish_epoch(epoch, batch_min, batch_exp, val, start, on_epoch);
  }
  return finish(val);
}

void Step1Trainer::finish_epoch(int epoch, const std::vector<torch::Tensor>& batch_min,
                                const std::vector<torch::Tensor>& batch_exp, const ModelBatch& val,
                                std::chrono::steady_clock::time_point start,
                                const Step1EpochCallback& on_epoch) {
  const auto batches = static_cast<double>(batch_min.size());
  Step1EpochStats stats;
  stats.epoch = epoch;
  stats.steps = steps_;
  stats.l_min = torch::stack(batch_min).sum().item<double>() / batches;
  stats.l_exp = torch::stack(batch_exp).sum().item<double>() / batches;
  if (val.states.defined()) {
    const Step1LossValues v =
        evaluate_step1_losses(*model_, val.states, val.deltas, options_.eval_batch_size);
    stats.val_l_min = v.l_min;
    stats.val_l_exp = v.l_exp;
  }
  // Checked once per epoch: the epoch's losses are already synchronised here.
  require_finite(stats.l_min, "ILPO step 1 L_min (epoch " + std::to_string(epoch) + ")");
  require_finite(stats.l_exp, "ILPO step 1 L_exp (epoch " + std::to_string(epoch) + ")");
  if (val.states.defined())
    require_finite(stats.val_l_min,
                   "ILPO step 1 validation L_min (epoch " + std::to_string(epoch) + ")");
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info(
      "ilpo step 1: epoch {}/{} L_min {:.5f} L_exp {:.5f} val L_min {:.5f} L_exp {:.5f} ({:.1f} s)",
      epoch, options_.epochs, stats.l_min, stats.l_exp, stats.val_l_min, stats.val_l_exp,
      stats.seconds);
  history_.push_back(stats);
  if (on_epoch) on_epoch(stats);
}

Step1Summary Step1Trainer::finish(const ModelBatch& val) {
  model_->eval();
  Step1Summary summary;
  summary.epochs = options_.epochs;
  summary.steps = steps_;
  summary.batch_size = options_.batch_size;
  summary.adam = options_.adam;
  summary.normalize = options_.normalize;
  summary.seed = options_.seed;
  if (!history_.empty()) {
    summary.l_min = history_.back().l_min;
    summary.l_exp = history_.back().l_exp;
    summary.val_l_min = history_.back().val_l_min;
    summary.val_l_exp = history_.back().val_l_exp;
  } else if (val.states.defined()) {
    const Step1LossValues v =
        evaluate_step1_losses(*model_, val.states, val.deltas, options_.eval_batch_size);
    summary.val_l_min = v.l_min;
    summary.val_l_exp = v.l_exp;
  }
  return summary;
}

Step1Summary Step1Trainer::fit(data::ImageBatchStream& stream, const data::Transitions& validation,
                               const Step1EpochCallback& on_epoch) {
  if (options_.normalize)
    throw InputError(
        "step 1: normalize is not supported when streaming images (they are "
        "already scaled to [0, 1])");
  if (stream.batches_per_epoch() < 1)
    throw InputError("step 1: " + std::to_string(stream.transitions()) +
                     " training transitions, fewer than one batch");
  ModelBatch val;
  if (validation.size() > 0) val = to_model_coordinates(*model_, validation);
  const torch::Device device = model_->state_norm->mean().device();
  std::vector<int64_t> shape{0};
  for (int64_t d : stream.chw_shape()) shape.push_back(d);
  model_->train();
  data::ImageBatch batch;
  for (int epoch = 1; epoch <= options_.epochs; ++epoch) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<torch::Tensor> batch_min, batch_exp;
    while (stream.next(batch)) {
      if (batch.epoch != epoch)
        throw std::logic_error("step 1: the image stream is at another epoch than the trainer");
      shape[0] = batch.rows;
      // The batch's buffers stay alive until the next call to next(), after this step.
      const torch::Tensor s =
          torch::from_blob(batch.states.data(), shape, torch::kFloat32).to(device);
      const torch::Tensor s2 =
          torch::from_blob(batch.next_states.data(), shape, torch::kFloat32).to(device);
      const Step1Losses losses = step(model_->to_model_states(s), model_->to_model_deltas(s2 - s));
      batch_min.push_back(losses.l_min);
      batch_exp.push_back(losses.l_exp);
    }
    if (batch_min.empty())
      throw std::logic_error("step 1: the image stream ran out before epoch " +
                             std::to_string(epoch));
    finish_epoch(epoch, batch_min, batch_exp, val, start, on_epoch);
  }
  return finish(val);
}

}  // namespace ilpo::methods
