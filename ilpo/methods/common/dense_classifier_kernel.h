#pragma once
/// The forward and backward pass of a fully connected classifier (nets::DenseClassifierLayout:
/// BC's policy, BCO's policy and inverse model), written out by hand as BLAS calls and loops over
/// buffers allocated once, with the mean cross-entropy as the loss.
///
/// At batch 32 LibTorch's autograd spends as long dispatching, recording and allocating for
/// these networks' dozen operators as it spends multiplying (docs/performance.md); this pass
/// computes the same loss and gradients with the products and a few vectorised loops only.
/// Like ILPO's MlpStep1Kernel it writes the gradients straight into the parameters' .grad()
/// tensors (CPU float32 and contiguous, as common::FlatAdam's views are), and the caller steps
/// its optimiser. `predict` is the same forward pass without gradients, in chunks of rows.

#include <cstdint>
#include <vector>

#include "ilpo/nets/dense_layout.h"

namespace ilpo::methods {

class DenseClassifierKernel {
 public:
  /// Whether the pass can run `layout`: every tensor defined, CPU float32 and contiguous, every
  /// parameter with a gradient of its shape, layer sizes that chain, and the head's last layer
  /// without activation (it gives logits).
  static bool supports(const nets::DenseClassifierLayout& layout);

  /// Binds to the layout's tensors (their storage must not move afterwards: build the optimiser
  /// first) for training batches of `batch` rows. Throws std::invalid_argument when
  /// !supports(layout).
  DenseClassifierKernel(nets::DenseClassifierLayout layout, int64_t batch);

  /// One forward and backward pass over `rows` (at most batch()) rows of `inputs` (layout.inputs
  /// pointers, each to rows x D raw floats, rows contiguous) and their class `labels`.
  /// Overwrites every parameter's gradient with d(mean cross-entropy) and returns that mean.
  double train_step(const std::vector<const float*>& inputs, const int64_t* labels, int64_t rows);

  /// argmax of the logits of `rows` rows of `inputs` into `classes` (the first maximum on ties,
  /// as torch::argmax).
  void predict(const std::vector<const float*>& inputs, int64_t rows, int64_t* classes);

  int64_t batch() const { return batch_; }
  int64_t input_size() const { return input_size_; }

 private:
  struct Layer {
    const float* weight = nullptr;
    const float* bias = nullptr;
    float* weight_grad = nullptr;
    float* bias_grad = nullptr;
    int64_t in = 0, out = 0;
    bool lrelu = false;
  };
  // One pass's activations for `rows` rows (tower layers run over inputs x rows rows).
  struct Activations {
    std::vector<float> x;                       // standardised inputs, inputs * rows x D
    std::vector<std::vector<float>> pre, post;  // per layer, tower then head; post empty if linear
    std::vector<float> joint;                   // the towers' outputs side by side (inputs > 1)
    void allocate(const std::vector<Layer>& layers, size_t tower_layers, int64_t inputs,
                  int64_t rows, int64_t input_size);
  };
  // Forward over `rows` rows into `a`; returns the logits (rows x classes).
  const float* forward(const std::vector<const float*>& inputs, int64_t rows, Activations& a);
  const float* output_of(const Activations& a, size_t layer) const;

  nets::DenseClassifierLayout layout_;  // keeps the tensors alive
  std::vector<Layer> layers_;           // tower layers first, then head layers
  size_t tower_layers_ = 0;
  int64_t batch_, inputs_, input_size_, classes_;
  float leak_;
  const float* mean_ = nullptr;
  const float* stddev_ = nullptr;
  Activations train_, predict_;
  std::vector<float> d_logits_, d_a_, d_b_, d_joint_;
};

}  // namespace ilpo::methods
