#pragma once
/// The building blocks of the project's hand-written forward and backward passes (ILPO step 1's
/// MLP kernel, the dense classifier pass of BC and BCO): row-major matrix products through CBLAS
/// and the elementwise loops around them, over raw float buffers.
///
/// The loops are written branch-free over __restrict pointers so that they vectorise, and are
/// defined out of line: inlined into a large pass, GCC 12 compiled them to scalar code (perf
/// annotate), and a unity build would otherwise inline them again.

#include <algorithm>
#include <cstdint>

namespace ilpo::common {

/// Row-major C (m x n) = op(A) op(B) + beta C, where op(X) is X or its transpose and A, B are
/// stored densely (their row lengths follow from m, n, k and the transpositions).
void gemm(bool trans_a, bool trans_b, int64_t m, int64_t n, int64_t k, const float* a,
          const float* b, float* c, float beta = 0.0f);

/// max(v, 0) + leak * min(v, 0), which is exactly LibTorch's leaky_relu(v, leak).
inline float lrelu(float v, float leak) {
  return std::max(v, 0.0f) + leak * std::min(v, 0.0f);
}

/// y (rows x cols) = lrelu(x + bias broadcast over rows); x keeps the pre-activation.
void add_bias_lrelu(float* __restrict x, const float* __restrict bias, float* __restrict y,
                    int64_t rows, int64_t cols, float leak);

/// Each of `rows` rows of x (rows x cols) set to bias: the start of LibTorch's addmm, which a
/// product with beta = 1 then adds to.
void fill_rows(float* __restrict x, const float* __restrict bias, int64_t rows, int64_t cols);

/// y[i] = lrelu(x[i]) for n elements.
void lrelu_into(const float* __restrict x, float* __restrict y, int64_t n, float leak);

/// grad *= lrelu'(pre), LibTorch's convention: the slope is `leak` at exactly zero.
void lrelu_backward(float* __restrict grad, const float* __restrict pre, int64_t n, float leak);

/// pre = hs + bias + hl; act = lrelu(pre) (ILPO's generator layer on [s; latent], split).
void hidden_lrelu(const float* __restrict hs, const float* __restrict bias,
                  const float* __restrict hl, float* __restrict pre, float* __restrict act,
                  int64_t n, float leak);

/// out[c] = Σ_r x[r][c]: a bias gradient.
void column_sums(const float* __restrict x, int64_t rows, int64_t cols, float* __restrict out);

}  // namespace ilpo::common
