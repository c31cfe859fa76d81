#include "ilpo/methods/ilpo/mlp_step1_kernel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <torch/torch.h>

#include "ilpo/common/dense_ops.h"

namespace ilpo::methods {
namespace {

using common::add_bias_lrelu;
using common::column_sums;
using common::gemm;
using common::hidden_lrelu;
using common::lrelu_backward;

bool kernel_ready(const torch::Tensor& t) {
  return t.defined() && t.device().is_cpu() && t.scalar_type() == torch::kFloat32 &&
         t.is_contiguous();
}

// An MLP model with the split first generator layer: the network the kernel is written for.
bool supports_architecture(const nets::LatentModelOptions& o) {
  return o.kind == nets::NetKind::Mlp && o.split_first_layer && !o.state_action_layer &&
         o.observation_shape.size() == 1;
}

}  // namespace

bool MlpStep1Kernel::supports(nets::LatentModelImpl& model) {
  if (!supports_architecture(model.options())) return false;
  const auto params = model.named_parameters(/*recurse=*/true);
  if (params.size() != nets::mlp_parameter_names().size()) return false;
  for (const std::string& name : nets::mlp_parameter_names()) {
    const torch::Tensor* p = params.find(name);
    if (p == nullptr || !kernel_ready(*p) || !kernel_ready(p->grad())) return false;
  }
  return true;
}

bool MlpStep1Kernel::supports_stacked(const nets::LatentModelOptions& options,
                                      const std::vector<torch::Tensor>& stacked) {
  if (!supports_architecture(options) || stacked.size() != nets::mlp_parameter_names().size())
    return false;
  for (const torch::Tensor& p : stacked)
    if (!kernel_ready(p) || !kernel_ready(p.grad())) return false;
  return true;
}

MlpStep1Kernel::MlpStep1Kernel(nets::LatentModelImpl& model, int64_t batch) : batch_(batch) {
  if (!supports(model)) throw std::invalid_argument("MlpStep1Kernel: unsupported model");
  const auto params = model.named_parameters(true);
  bind_all(
      [&](size_t i) {
        const torch::Tensor& p = params[nets::mlp_parameter_names()[i]];
        return std::make_pair(p, p.grad());
      },
      model.options().leak);
}

MlpStep1Kernel::MlpStep1Kernel(const nets::LatentModelImpl& model,
                               const std::vector<torch::Tensor>& stacked, int64_t copy,
                               int64_t batch)
    : batch_(batch) {
  if (!supports_stacked(model.options(), stacked))
    throw std::invalid_argument("MlpStep1Kernel: unsupported stacked model");
  const auto& names = nets::mlp_parameter_names();
  const auto model_params = model.named_parameters(true);
  for (size_t i = 0; i < stacked.size(); ++i)
    if (copy < 0 || copy >= stacked[i].size(0) ||
        stacked[i][0].sizes() != model_params[names[i]].sizes())
      throw std::invalid_argument("MlpStep1Kernel: stacked " + names[i] + " cannot be bound");
  bind_all([&](size_t i) { return std::make_pair(stacked[i][copy], stacked[i].grad()[copy]); },
           model.options().leak);
}

void MlpStep1Kernel::bind_all(
    const std::function<std::pair<torch::Tensor, torch::Tensor>(size_t)>& lookup, double leak) {
  std::vector<std::pair<torch::Tensor, torch::Tensor>> p;
  for (size_t i = 0; i < nets::mlp_parameter_names().size(); ++i) p.push_back(lookup(i));
  enc_hidden_ = p[0].first.size(0);
  d_ = p[0].first.size(1);
  embedding_ = p[2].first.size(0);
  latent_embedding_ = p[4].first.size(0);
  latents_ = p[4].first.size(1);
  hidden_ = p[6].first.size(0);
  leak_ = static_cast<float>(leak);
  const int64_t d = d_, he = enc_hidden_, e = embedding_, z = latents_, l = latent_embedding_,
                h = hidden_;
  const std::vector<std::vector<int64_t>> shapes{{he, d}, {he},   {e, he}, {e}, {l, z}, {l}, {h, e},
                                                 {h},     {h, l}, {d, h},  {d}, {z, e}, {z}};
  Param* slots[] = {&w1_, &b1_, &w2_, &b2_, &wl_, &bl_, &ws_, &bs_, &wll_, &wo_, &bo_, &wp_, &bp_};
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i].first.sizes().vec() != shapes[i] || p[i].second.sizes().vec() != shapes[i])
      throw std::invalid_argument("MlpStep1Kernel: " + nets::mlp_parameter_names()[i] +
                                  " has an unexpected shape");
    *slots[i] = {p[i].first.data_ptr<float>(), p[i].second.data_ptr<float>()};
  }
  const auto sized = [](std::vector<float>& v, int64_t n) { v.assign(static_cast<size_t>(n), 0); };
  const int64_t b = batch_;
  sized(h1_, b * he), sized(a1_, b * he), sized(emb_, b * e), sized(s_, b * e);
  sized(lat_pre_, z * l), sized(lat_, z * l), sized(hs_, b * h), sized(hl_, z * h);
  sized(hid_, b * z * h), sized(ah_, b * z * h), sized(g_, b * z * d);
  sized(logits_, b * z), sized(p_, b * z), sized(residual_, b * d), sized(d_g_, b * d);
  sized(d_logits_, b * z), sized(ah_win_, b * h), sized(d_hid_, b * h), sized(d_hl_, z * h);
  sized(d_lat_, z * l), sized(d_s_, b * e), sized(d_a1_, b * he);
  winner_.assign(static_cast<size_t>(b), 0);
}

Step1LossValues MlpStep1Kernel::run(const torch::Tensor& states, const torch::Tensor& deltas) {
  const int64_t b = batch_, d = d_, he = enc_hidden_, e = embedding_, z = latents_,
                l = latent_embedding_, h = hidden_;
  if (states.sizes() != torch::IntArrayRef{b, d} || deltas.sizes() != torch::IntArrayRef{b, d} ||
      !states.is_contiguous() || !deltas.is_contiguous() ||
      states.scalar_type() != torch::kFloat32 || deltas.scalar_type() != torch::kFloat32 ||
      !states.device().is_cpu() || !deltas.device().is_cpu())
    throw std::invalid_argument("MlpStep1Kernel::run: expected contiguous CPU float32 " +
                                std::to_string(b) + " x " + std::to_string(d) + " batches");
  const float* x = states.data_ptr<float>();
  const float* target = deltas.data_ptr<float>();
  const float leak = leak_;

  // Forward. E_p: a1 = lrelu(x W1ᵀ + b1), emb = a1 W2ᵀ + b2; G and π both read s = lrelu(emb).
  gemm(false, true, b, he, d, x, w1_.value, h1_.data());
  add_bias_lrelu(h1_.data(), b1_.value, a1_.data(), b, he, leak);
  gemm(false, true, b, e, he, a1_.data(), w2_.value, emb_.data());
  add_bias_lrelu(emb_.data(), b2_.value, s_.data(), b, e, leak);
  // fc_latent on eye(Z) is its weight's transpose plus the bias.
  for (int64_t zi = 0; zi < z; ++zi)
    for (int64_t li = 0; li < l; ++li) lat_pre_[zi * l + li] = wl_.value[li * z + zi];
  add_bias_lrelu(lat_pre_.data(), bl_.value, lat_.data(), z, l, leak);
  gemm(false, true, b, h, e, s_.data(), ws_.value, hs_.data());
  gemm(false, true, z, h, l, lat_.data(), wll_.value, hl_.data());
  for (int64_t bi = 0; bi < b; ++bi)
    for (int64_t zi = 0; zi < z; ++zi) {
      float* pre = hid_.data() + (bi * z + zi) * h;
      float* act = ah_.data() + (bi * z + zi) * h;
      const float* hs = hs_.data() + bi * h;
      const float* hl = hl_.data() + zi * h;
      hidden_lrelu(hs, bs_.value, hl, pre, act, h, leak);
    }
  gemm(false, true, b * z, d, h, ah_.data(), wo_.value, g_.data());
  for (int64_t r = 0; r < b * z; ++r)
    for (int64_t k = 0; k < d; ++k) g_[r * d + k] += bo_.value[k];
  gemm(false, true, b, z, e, s_.data(), wp_.value, logits_.data());

  // Losses, and their gradients with respect to G's winning rows and to π's logits.
  const float two_over_b = 2.0f / static_cast<float>(b);
  double l_min = 0.0, l_exp = 0.0;
  for (int64_t bi = 0; bi < b; ++bi) {
    const float* t = target + bi * d;
    const float* g = g_.data() + bi * z * d;
    int64_t best = 0;
    float best_error = 0.0f;
    for (int64_t zi = 0; zi < z; ++zi) {
      float error = 0.0f;
      for (int64_t k = 0; k < d; ++k) {
        const float diff = g[zi * d + k] - t[k];
        error += diff * diff;
      }
      if (zi == 0 || error < best_error) best = zi, best_error = error;
    }
    winner_[bi] = best;
    l_min += best_error;
    for (int64_t k = 0; k < d; ++k) d_g_[bi * d + k] = two_over_b * (g[best * d + k] - t[k]);

    float* logit = logits_.data() + bi * z;
    float* p = p_.data() + bi * z;
    float top = -INFINITY;
    for (int64_t zi = 0; zi < z; ++zi) top = std::max(top, logit[zi] += bp_.value[zi]);
    float total = 0.0f;
    for (int64_t zi = 0; zi < z; ++zi) total += (p[zi] = std::exp(logit[zi] - top));
    for (int64_t zi = 0; zi < z; ++zi) p[zi] /= total;
    float* r = residual_.data() + bi * d;
    float row_exp = 0.0f;  // per row in float, as autograd's float32 pass: overflow stays inf
    for (int64_t k = 0; k < d; ++k) {
      float mix = 0.0f;
      for (int64_t zi = 0; zi < z; ++zi) mix += p[zi] * g[zi * d + k];
      r[k] = mix - t[k];
      row_exp += r[k] * r[k];
    }
    l_exp += row_exp;
    // dL_exp/dp_z = (2/B) <G_z, r> (G is a constant to L_exp), then through the softmax.
    float* dl = d_logits_.data() + bi * z;
    float mean = 0.0f;
    for (int64_t zi = 0; zi < z; ++zi) {
      float dot = 0.0f;
      for (int64_t k = 0; k < d; ++k) dot += g[zi * d + k] * r[k];
      dl[zi] = two_over_b * dot;
      mean += p[zi] * dl[zi];
    }
    for (int64_t zi = 0; zi < z; ++zi) dl[zi] = p[zi] * (dl[zi] - mean);
  }

  // G's backward over the winning rows only: every other row's gradient is zero.
  for (int64_t bi = 0; bi < b; ++bi) {
    const int64_t row = bi * z + winner_[bi];
    std::copy_n(ah_.data() + row * h, h, ah_win_.data() + bi * h);
  }
  gemm(true, false, d, h, b, d_g_.data(), ah_win_.data(), wo_.grad);
  column_sums(d_g_.data(), b, d, bo_.grad);
  gemm(false, false, b, h, d, d_g_.data(), wo_.value, d_hid_.data());
  std::fill(d_hl_.begin(), d_hl_.end(), 0.0f);
  for (int64_t bi = 0; bi < b; ++bi) {
    float* dh = d_hid_.data() + bi * h;
    lrelu_backward(dh, hid_.data() + (bi * z + winner_[bi]) * h, h, leak);
    float* __restrict dhl = d_hl_.data() + winner_[bi] * h;
    for (int64_t k = 0; k < h; ++k) dhl[k] += dh[k];
  }
  gemm(true, false, h, e, b, d_hid_.data(), s_.data(), ws_.grad);
  column_sums(d_hid_.data(), b, h, bs_.grad);
  gemm(false, false, b, e, h, d_hid_.data(), ws_.value, d_s_.data());
  gemm(true, false, h, l, z, d_hl_.data(), lat_.data(), wll_.grad);
  gemm(false, false, z, l, h, d_hl_.data(), wll_.value, d_lat_.data());
  lrelu_backward(d_lat_.data(), lat_pre_.data(), z * l, leak);
  for (int64_t li = 0; li < l; ++li) {
    float sum = 0.0f;
    for (int64_t zi = 0; zi < z; ++zi) sum += (wl_.grad[li * z + zi] = d_lat_[zi * l + li]);
    bl_.grad[li] = sum;
  }

  // π's backward, accumulated into the same d s as G's.
  gemm(true, false, z, e, b, d_logits_.data(), s_.data(), wp_.grad);
  column_sums(d_logits_.data(), b, z, bp_.grad);
  gemm(false, false, b, e, z, d_logits_.data(), wp_.value, d_s_.data(), /*beta=*/1.0f);

  // E_p's backward.
  lrelu_backward(d_s_.data(), emb_.data(), b * e, leak);
  gemm(true, false, e, he, b, d_s_.data(), a1_.data(), w2_.grad);
  column_sums(d_s_.data(), b, e, b2_.grad);
  gemm(false, false, b, he, e, d_s_.data(), w2_.value, d_a1_.data());
  lrelu_backward(d_a1_.data(), h1_.data(), b * he, leak);
  gemm(true, false, he, d, b, d_a1_.data(), x, w1_.grad);
  column_sums(d_a1_.data(), b, he, b1_.grad);

  // Means beyond float's range are inf, as they would be in autograd's float32 losses (and as
  // the divergence checks expect).
  const auto as_float = [](double v) {
    return std::abs(v) <= std::numeric_limits<float>::max() ? v : v * INFINITY;
  };
  return {as_float(l_min / static_cast<double>(b)), as_float(l_exp / static_cast<double>(b))};
}

}  // namespace ilpo::methods
