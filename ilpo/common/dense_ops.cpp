#include "ilpo/common/dense_ops.h"

#include <cblas.h>

#include <cstring>

namespace ilpo::common {

#define ILPO_DENSE_LOOP __attribute__((noinline))

void gemm(bool trans_a, bool trans_b, int64_t m, int64_t n, int64_t k, const float* a,
          const float* b, float* c, float beta) {
  cblas_sgemm(CblasRowMajor, trans_a ? CblasTrans : CblasNoTrans,
              trans_b ? CblasTrans : CblasNoTrans, static_cast<int>(m), static_cast<int>(n),
              static_cast<int>(k), 1.0f, a, static_cast<int>(trans_a ? m : k), b,
              static_cast<int>(trans_b ? k : n), beta, c, static_cast<int>(n));
}

ILPO_DENSE_LOOP void add_bias_lrelu(float* __restrict x, const float* __restrict bias,
                                    float* __restrict y, int64_t rows, int64_t cols, float leak) {
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t c = 0; c < cols; ++c) {
      const float v = x[r * cols + c] + bias[c];
      x[r * cols + c] = v;
      y[r * cols + c] = lrelu(v, leak);
    }
}

ILPO_DENSE_LOOP void fill_rows(float* __restrict x, const float* __restrict bias, int64_t rows,
                               int64_t cols) {
  for (int64_t r = 0; r < rows; ++r) std::memcpy(x + r * cols, bias, sizeof(float) * cols);
}

ILPO_DENSE_LOOP void lrelu_into(const float* __restrict x, float* __restrict y, int64_t n,
                                float leak) {
  for (int64_t i = 0; i < n; ++i) y[i] = lrelu(x[i], leak);
}

// A plain `pre > 0 ? g : g * leak` compiles to a branch per element (GCC will not speculate the
// multiply under -ftrapping-math), so both results are formed and one is picked with a bit mask.
ILPO_DENSE_LOOP void lrelu_backward(float* __restrict grad, const float* __restrict pre, int64_t n,
                                    float leak) {
  for (int64_t i = 0; i < n; ++i) {
    const float g = grad[i], scaled = g * leak;
    uint32_t keep, leaked;
    std::memcpy(&keep, &g, sizeof keep);
    std::memcpy(&leaked, &scaled, sizeof leaked);
    const uint32_t mask = 0u - static_cast<uint32_t>(pre[i] > 0.0f);
    const uint32_t picked = (keep & mask) | (leaked & ~mask);
    std::memcpy(&grad[i], &picked, sizeof picked);
  }
}

ILPO_DENSE_LOOP void hidden_lrelu(const float* __restrict hs, const float* __restrict bias,
                                  const float* __restrict hl, float* __restrict pre,
                                  float* __restrict act, int64_t n, float leak) {
  for (int64_t k = 0; k < n; ++k) {
    const float v = hs[k] + bias[k] + hl[k];
    pre[k] = v;
    act[k] = lrelu(v, leak);
  }
}

ILPO_DENSE_LOOP void column_sums(const float* __restrict x, int64_t rows, int64_t cols,
                                 float* __restrict out) {
  std::fill(out, out + cols, 0.0f);
  for (int64_t r = 0; r < rows; ++r)
    for (int64_t c = 0; c < cols; ++c) out[c] += x[r * cols + c];
}

#undef ILPO_DENSE_LOOP  // this file may share a unity-build translation unit with others

}  // namespace ilpo::common
