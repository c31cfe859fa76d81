#include "ilpo/common/flat_adam.h"

#include <cmath>

#include <torch/torch.h>

#if defined(__x86_64__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "base/input_error.h"

namespace ilpo::common {
namespace {

// One pass over the buffers: m <- b1 m + (1 - b1) g; v <- b2 v + (1 - b2) g²;
// p <- p - step · m / (sqrt(v) + eps_hat). Written with SSE2 (baseline on x86-64) because the
// compiler will not vectorise std::sqrt without -fno-math-errno; five separate ATen passes over
// the same buffers cost twice as much.
void adam_update_cpu(float* p, const float* g, float* m, float* v, int64_t n, float b1, float b2,
                     float step, float eps_hat) {
  int64_t i = 0;
#if defined(__SSE2__)
  const __m128 vb1 = _mm_set1_ps(b1), vb1c = _mm_set1_ps(1.0f - b1);
  const __m128 vb2 = _mm_set1_ps(b2), vb2c = _mm_set1_ps(1.0f - b2);
  const __m128 vstep = _mm_set1_ps(step), veps = _mm_set1_ps(eps_hat);
  for (; i + 4 <= n; i += 4) {
    const __m128 gi = _mm_loadu_ps(g + i);
    const __m128 mi = _mm_add_ps(_mm_mul_ps(vb1, _mm_loadu_ps(m + i)), _mm_mul_ps(vb1c, gi));
    const __m128 vi =
        _mm_add_ps(_mm_mul_ps(vb2, _mm_loadu_ps(v + i)), _mm_mul_ps(vb2c, _mm_mul_ps(gi, gi)));
    _mm_storeu_ps(m + i, mi);
    _mm_storeu_ps(v + i, vi);
    const __m128 update = _mm_div_ps(_mm_mul_ps(vstep, mi), _mm_add_ps(_mm_sqrt_ps(vi), veps));
    _mm_storeu_ps(p + i, _mm_sub_ps(_mm_loadu_ps(p + i), update));
  }
#endif
  for (; i < n; ++i) {
    const float mi = b1 * m[i] + (1.0f - b1) * g[i];
    const float vi = b2 * v[i] + (1.0f - b2) * g[i] * g[i];
    m[i] = mi;
    v[i] = vi;
    p[i] -= step * mi / (std::sqrt(vi) + eps_hat);
  }
}

#if defined(__x86_64__) && defined(__GNUC__)
// The same update, 8 or 16 floats at a time, compiled for AVX2 / AVX-512 and chosen at run time
// (the build targets baseline x86-64): 2.4x faster than SSE2 on a CartPole model's 101k
// parameters here, where the square root and division bound the pass. Same operations in the
// same order and no fused multiply-add (AVX-512F has FMA, and GCC contracts a*b+c by default,
// hence fp-contract=off): bit for bit the SSE2 path's result on every machine.
__attribute__((target("avx2"))) void adam_update_avx2(float* p, const float* g, float* m, float* v,
                                                      int64_t n, float b1, float b2, float step,
                                                      float eps_hat) {
  const __m256 vb1 = _mm256_set1_ps(b1), vb1c = _mm256_set1_ps(1.0f - b1);
  const __m256 vb2 = _mm256_set1_ps(b2), vb2c = _mm256_set1_ps(1.0f - b2);
  const __m256 vstep = _mm256_set1_ps(step), veps = _mm256_set1_ps(eps_hat);
  int64_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 gi = _mm256_loadu_ps(g + i);
    const __m256 mi =
        _mm256_add_ps(_mm256_mul_ps(vb1, _mm256_loadu_ps(m + i)), _mm256_mul_ps(vb1c, gi));
    const __m256 vi = _mm256_add_ps(_mm256_mul_ps(vb2, _mm256_loadu_ps(v + i)),
                                    _mm256_mul_ps(vb2c, _mm256_mul_ps(gi, gi)));
    _mm256_storeu_ps(m + i, mi);
    _mm256_storeu_ps(v + i, vi);
    const __m256 update =
        _mm256_div_ps(_mm256_mul_ps(vstep, mi), _mm256_add_ps(_mm256_sqrt_ps(vi), veps));
    _mm256_storeu_ps(p + i, _mm256_sub_ps(_mm256_loadu_ps(p + i), update));
  }
  adam_update_cpu(p + i, g + i, m + i, v + i, n - i, b1, b2, step, eps_hat);
}

// GCC 12 warns about its own _mm512_undefined_ps inside _mm512_sqrt_ps here (a false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
__attribute__((target("avx512f"), optimize("fp-contract=off"))) void adam_update_avx512(
    float* p, const float* g, float* m, float* v, int64_t n, float b1, float b2, float step,
    float eps_hat) {
  const __m512 vb1 = _mm512_set1_ps(b1), vb1c = _mm512_set1_ps(1.0f - b1);
  const __m512 vb2 = _mm512_set1_ps(b2), vb2c = _mm512_set1_ps(1.0f - b2);
  const __m512 vstep = _mm512_set1_ps(step), veps = _mm512_set1_ps(eps_hat);
  int64_t i = 0;
  for (; i + 16 <= n; i += 16) {
    const __m512 gi = _mm512_loadu_ps(g + i);
    const __m512 mi =
        _mm512_add_ps(_mm512_mul_ps(vb1, _mm512_loadu_ps(m + i)), _mm512_mul_ps(vb1c, gi));
    const __m512 vi = _mm512_add_ps(_mm512_mul_ps(vb2, _mm512_loadu_ps(v + i)),
                                    _mm512_mul_ps(vb2c, _mm512_mul_ps(gi, gi)));
    _mm512_storeu_ps(m + i, mi);
    _mm512_storeu_ps(v + i, vi);
    const __m512 update =
        _mm512_div_ps(_mm512_mul_ps(vstep, mi), _mm512_add_ps(_mm512_sqrt_ps(vi), veps));
    _mm512_storeu_ps(p + i, _mm512_sub_ps(_mm512_loadu_ps(p + i), update));
  }
  adam_update_cpu(p + i, g + i, m + i, v + i, n - i, b1, b2, step, eps_hat);
}
#pragma GCC diagnostic pop
#endif

using AdamUpdate = void (*)(float*, const float*, float*, float*, int64_t, float, float, float,
                            float);

AdamUpdate best_adam_update() {
#if defined(__x86_64__) && defined(__GNUC__)
  if (__builtin_cpu_supports("avx512f")) return adam_update_avx512;
  if (__builtin_cpu_supports("avx2")) return adam_update_avx2;
#endif
  return adam_update_cpu;
}

}  // namespace

FlatAdam::FlatAdam(std::vector<torch::Tensor> parameters, AdamConfig config)
    : config_(config), parameters_(std::move(parameters)) {
  if (!(config.lr > 0.0)) throw InputError("adam: lr must be positive");
  if (!(config.beta1 >= 0.0 && config.beta1 < 1.0) || !(config.beta2 >= 0.0 && config.beta2 < 1.0))
    throw InputError("adam: betas must lie in [0, 1)");
  if (parameters_.empty()) throw InputError("adam: no parameters");
  int64_t total = 0;
  for (const auto& p : parameters_) total += p.numel();
  const auto options = parameters_.front().options().requires_grad(false);
  params_ = torch::empty({total}, options);
  grads_ = torch::zeros({total}, options);
  torch::NoGradGuard no_grad;
  int64_t offset = 0;
  for (auto& p : parameters_) {
    const int64_t n = p.numel();
    torch::Tensor slot = params_.narrow(0, offset, n).view(p.sizes());
    slot.copy_(p);
    p.set_data(slot);
    p.mutable_grad() = grads_.narrow(0, offset, n).view(p.sizes());
    offset += n;
  }
  exp_avg_ = torch::zeros_like(params_);
  exp_avg_sq_ = torch::zeros_like(params_);
  if (!(params_.is_cpu() && params_.scalar_type() == torch::kFloat32))
    denom_ = torch::empty_like(params_);
}

void FlatAdam::zero_grad() {
  grads_.zero_();
}

void FlatAdam::step() {
  torch::NoGradGuard no_grad;
  ++steps_;
  const double b1 = config_.beta1, b2 = config_.beta2;
  const double correction1 = 1.0 - std::pow(b1, static_cast<double>(steps_));
  const double correction2 = 1.0 - std::pow(b2, static_cast<double>(steps_));
  // torch::optim::Adam's p -= lr/c1 · m / (sqrt(v)/sqrt(c2) + eps), multiplied through by sqrt(c2).
  const double step = config_.lr * std::sqrt(correction2) / correction1;
  const double eps_hat = config_.eps * std::sqrt(correction2);
  if (params_.is_cpu() && params_.scalar_type() == torch::kFloat32) {
    static const AdamUpdate update = best_adam_update();
    update(params_.data_ptr<float>(), grads_.data_ptr<float>(), exp_avg_.data_ptr<float>(),
           exp_avg_sq_.data_ptr<float>(), params_.numel(), static_cast<float>(b1),
           static_cast<float>(b2), static_cast<float>(step), static_cast<float>(eps_hat));
    return;
  }
  exp_avg_.lerp_(grads_, 1.0 - b1);
  exp_avg_sq_.mul_(b2).addcmul_(grads_, grads_, 1.0 - b2);
  torch::sqrt_out(denom_, exp_avg_sq_);
  params_.addcdiv_(exp_avg_, denom_.add_(eps_hat), -step);
}

}  // namespace ilpo::common
