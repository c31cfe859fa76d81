#include "ilpo/ensemble/stacked_step1_losses.h"

#include <torch/torch.h>

namespace ilpo::ensemble {
namespace {

// One autograd node for both losses of all copies: at CartPole sizes the dozen-odd elementwise
// nodes the losses would otherwise make cost more than their arithmetic. L_exp's gradient stops
// at the deltas (stopgrad(G)); L_min's never reaches the logits.
struct StackedStep1LossFunction : public torch::autograd::Function<StackedStep1LossFunction> {
  static torch::autograd::variable_list forward(torch::autograd::AutogradContext* ctx,
                                                const torch::Tensor& deltas,
                                                const torch::Tensor& logits,
                                                const torch::Tensor& target) {
    const int64_t k = deltas.size(0), batch = deltas.size(1), z = deltas.size(2),
                  f = deltas.size(3);
    const torch::Tensor diff = deltas - target.unsqueeze(2);
    const auto [best, index] = diff.square().sum(-1).min(2);  // K x B
    const torch::Tensor p = torch::softmax(logits, 2);
    const torch::Tensor rows_deltas = deltas.reshape({k * batch, z, f});
    const torch::Tensor residual =
        torch::bmm(p.reshape({k * batch, 1, z}), rows_deltas).view({k, batch, f}) - target;
    ctx->save_for_backward({diff, index, p, residual, rows_deltas});
    return {best.mean(1), residual.square().sum({1, 2}).div_(static_cast<double>(batch))};
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* ctx,
                                                 torch::autograd::variable_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor &diff = saved[0], &index = saved[1], &p = saved[2], &residual = saved[3],
                        &rows_deltas = saved[4];
    const int64_t k = diff.size(0), batch = diff.size(1), z = diff.size(2), f = diff.size(3);
    const double scale = 2.0 / static_cast<double>(batch);
    torch::Tensor grad_deltas, grad_logits;
    if (grads[0].defined()) {
      // d/dG[k,b,z] of (1/B) Σ_b ||G[k,b,z*] - Δ[k,b]||², only at each row's winning latent z*.
      const torch::Tensor weight = torch::zeros({k, batch, z}, diff.options())
                                       .scatter_(2, index.unsqueeze(2), scale)
                                       .mul_(grads[0].view({k, 1, 1}));
      grad_deltas = diff * weight.unsqueeze(-1);
    }
    if (grads[1].defined()) {
      // d/dp[k,b,z] = (2/B) <G[k,b,z], residual[k,b]>, then through the softmax.
      const torch::Tensor grad_p = torch::bmm(rows_deltas, residual.reshape({k * batch, f, 1}))
                                       .view({k, batch, z})
                                       .mul_(grads[1].view({k, 1, 1}) * scale);
      grad_logits = torch::_softmax_backward_data(grad_p, p, 2, p.scalar_type());
    }
    return {grad_deltas, grad_logits, torch::Tensor()};
  }
};

}  // namespace

StackedStep1Losses stacked_step1_losses(const torch::Tensor& deltas, const torch::Tensor& logits,
                                        const torch::Tensor& target) {
  const auto losses = StackedStep1LossFunction::apply(deltas, logits, target);
  return {losses[0], losses[1]};
}

}  // namespace ilpo::ensemble
