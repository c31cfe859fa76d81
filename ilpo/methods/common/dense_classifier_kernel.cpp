#include "ilpo/methods/common/dense_classifier_kernel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <torch/torch.h>

#include "ilpo/common/dense_ops.h"

namespace ilpo::methods {
namespace {

constexpr int64_t kPredictChunk = 256;  // rows per forward pass in predict: stays in L2

bool ready(const torch::Tensor& t) {
  return t.defined() && t.device().is_cpu() && t.scalar_type() == torch::kFloat32 &&
         t.is_contiguous();
}

bool parameter_ready(const torch::Tensor& p) {
  return ready(p) && ready(p.grad()) && p.grad().sizes() == p.sizes();
}

}  // namespace

bool DenseClassifierKernel::supports(const nets::DenseClassifierLayout& layout) {
  if (layout.inputs < 1 || layout.tower.empty() || layout.head.empty() ||
      layout.head.back().lrelu || !ready(layout.mean) || !ready(layout.stddev) ||
      layout.mean.dim() != 1 || layout.stddev.sizes() != layout.mean.sizes())
    return false;
  int64_t width = layout.mean.size(0);
  const auto chain = [&width](const std::vector<nets::DenseLayer>& layers) {
    for (const nets::DenseLayer& l : layers) {
      if (!parameter_ready(l.weight) || !parameter_ready(l.bias) || l.weight.dim() != 2 ||
          l.weight.size(1) != width || l.bias.dim() != 1 || l.bias.size(0) != l.weight.size(0))
        return false;
      width = l.weight.size(0);
    }
    return true;
  };
  if (!chain(layout.tower)) return false;
  width *= layout.inputs;
  return chain(layout.head);
}

DenseClassifierKernel::DenseClassifierKernel(nets::DenseClassifierLayout layout, int64_t batch)
    : layout_(std::move(layout)), batch_(batch) {
  if (batch_ < 1 || !supports(layout_))
    throw std::invalid_argument("DenseClassifierKernel: unsupported layout or batch");
  inputs_ = layout_.inputs;
  input_size_ = layout_.mean.size(0);
  leak_ = layout_.leak;
  mean_ = layout_.mean.data_ptr<float>();
  stddev_ = layout_.stddev.data_ptr<float>();
  for (const auto* part : {&layout_.tower, &layout_.head})
    for (const nets::DenseLayer& l : *part)
      layers_.push_back({l.weight.data_ptr<float>(), l.bias.data_ptr<float>(),
                         l.weight.grad().data_ptr<float>(), l.bias.grad().data_ptr<float>(),
                         l.weight.size(1), l.weight.size(0), l.lrelu});
  tower_layers_ = layout_.tower.size();
  classes_ = layers_.back().out;
  train_.allocate(layers_, tower_layers_, inputs_, batch_, input_size_);
  int64_t largest = 0;  // the widest input gradient any layer produces
  for (size_t i = 0; i < layers_.size(); ++i)
    largest = std::max(largest, (i < tower_layers_ ? inputs_ : 1) * batch_ * layers_[i].in);
  d_a_.assign(static_cast<size_t>(largest), 0.0f);
  d_b_.assign(static_cast<size_t>(largest), 0.0f);
  d_logits_.assign(static_cast<size_t>(batch_ * classes_), 0.0f);
  d_joint_.assign(static_cast<size_t>(batch_ * layers_[tower_layers_].in), 0.0f);
}

void DenseClassifierKernel::Activations::allocate(const std::vector<Layer>& layers,
                                                  size_t tower_layers, int64_t inputs, int64_t rows,
                                                  int64_t input_size) {
  x.assign(static_cast<size_t>(inputs * rows * input_size), 0.0f);
  pre.assign(layers.size(), {});
  post.assign(layers.size(), {});
  for (size_t i = 0; i < layers.size(); ++i) {
    const int64_t n = (i < tower_layers ? inputs : 1) * rows * layers[i].out;
    pre[i].assign(static_cast<size_t>(n), 0.0f);
    if (layers[i].lrelu) post[i].assign(static_cast<size_t>(n), 0.0f);
  }
  if (inputs > 1) joint.assign(static_cast<size_t>(rows * layers[tower_layers].in), 0.0f);
}

const float* DenseClassifierKernel::output_of(const Activations& a, size_t layer) const {
  return layers_[layer].lrelu ? a.post[layer].data() : a.pre[layer].data();
}

const float* DenseClassifierKernel::forward(const std::vector<const float*>& inputs, int64_t rows,
                                            Activations& a) {
  if (static_cast<int64_t>(inputs.size()) != inputs_)
    throw std::invalid_argument("DenseClassifierKernel: expected " + std::to_string(inputs_) +
                                " inputs");
  const int64_t d = input_size_;
  // (x - mean) / std, as nets::Standardizer computes it (a division, not a reciprocal product).
  for (int64_t j = 0; j < inputs_; ++j)
    for (int64_t r = 0; r < rows; ++r) {
      const float* in = inputs[static_cast<size_t>(j)] + r * d;
      float* out = a.x.data() + (j * rows + r) * d;
      for (int64_t k = 0; k < d; ++k) out[k] = (in[k] - mean_[k]) / stddev_[k];
    }
  const float* input = a.x.data();
  for (size_t i = 0; i < layers_.size(); ++i) {
    const Layer& l = layers_[i];
    const int64_t n = (i < tower_layers_ ? inputs_ : 1) * rows;
    // bias, then the product added to it: LibTorch's addmm, the same sums in the same order.
    common::fill_rows(a.pre[i].data(), l.bias, n, l.out);
    common::gemm(false, true, n, l.out, l.in, input, l.weight, a.pre[i].data(), 1.0f);
    if (l.lrelu) common::lrelu_into(a.pre[i].data(), a.post[i].data(), n * l.out, leak_);
    input = output_of(a, i);
    if (i + 1 == tower_layers_ && inputs_ > 1) {
      // Row r of the head's input is [tower(x_0[r]), tower(x_1[r]), ...].
      for (int64_t r = 0; r < rows; ++r)
        for (int64_t j = 0; j < inputs_; ++j)
          std::copy_n(input + (j * rows + r) * l.out, l.out,
                      a.joint.data() + (r * inputs_ + j) * l.out);
      input = a.joint.data();
    }
  }
  return input;
}

double DenseClassifierKernel::train_step(const std::vector<const float*>& inputs,
                                         const int64_t* labels, int64_t rows) {
  if (rows < 1 || rows > batch_)
    throw std::invalid_argument("DenseClassifierKernel: " + std::to_string(rows) +
                                " rows for a pass bound to " + std::to_string(batch_));
  const int64_t b = rows, c = classes_;
  const float* logits = forward(inputs, b, train_);

  // Mean cross-entropy and its gradient (softmax - one-hot) / B.
  const float inv_b = 1.0f / static_cast<float>(b);
  double loss = 0.0;
  for (int64_t r = 0; r < b; ++r) {
    const float* l = logits + r * c;
    float* g = d_logits_.data() + r * c;
    const int64_t y = labels[r];
    if (y < 0 || y >= c)
      throw std::invalid_argument("DenseClassifierKernel: label " + std::to_string(y) +
                                  " out of range");
    const float top = *std::max_element(l, l + c);
    float total = 0.0f;
    for (int64_t k = 0; k < c; ++k) total += (g[k] = std::exp(l[k] - top));
    loss += static_cast<double>(std::log(total) - (l[y] - top));
    for (int64_t k = 0; k < c; ++k) g[k] = g[k] / total * inv_b;
    g[y] -= inv_b;
  }

  const float* d_out = d_logits_.data();
  for (size_t i = layers_.size(); i-- > 0;) {
    const Layer& l = layers_[i];
    const int64_t n = (i < tower_layers_ ? inputs_ : 1) * b;
    const float* input = i == 0                              ? train_.x.data()
                         : i == tower_layers_ && inputs_ > 1 ? train_.joint.data()
                                                             : output_of(train_, i - 1);
    common::gemm(true, false, l.out, l.in, n, d_out, input, l.weight_grad);
    common::column_sums(d_out, n, l.out, l.bias_grad);
    if (i == 0) break;  // the inputs need no gradient
    float* d_in = (d_out == d_a_.data()) ? d_b_.data() : d_a_.data();
    if (i == tower_layers_ && inputs_ > 1) {
      // Back through the concatenation: split each row's gradient over the towers' rows.
      common::gemm(false, false, n, l.in, l.out, d_out, l.weight, d_joint_.data());
      const int64_t e = layers_[i - 1].out;
      for (int64_t r = 0; r < b; ++r)
        for (int64_t j = 0; j < inputs_; ++j)
          std::copy_n(d_joint_.data() + (r * inputs_ + j) * e, e, d_in + (j * b + r) * e);
    } else {
      common::gemm(false, false, n, l.in, l.out, d_out, l.weight, d_in);
    }
    const Layer& below = layers_[i - 1];
    if (below.lrelu)
      common::lrelu_backward(d_in, train_.pre[i - 1].data(),
                             (i - 1 < tower_layers_ ? inputs_ : 1) * b * below.out, leak_);
    d_out = d_in;
  }
  // A mean beyond float's range is inf, as autograd's float32 loss would be.
  const double mean = loss / static_cast<double>(b);
  return std::abs(mean) <= std::numeric_limits<float>::max() ? mean : mean * INFINITY;
}

void DenseClassifierKernel::predict(const std::vector<const float*>& inputs, int64_t rows,
                                    int64_t* classes) {
  if (predict_.x.empty())  // on first use: a trainer that only trains never allocates these
    predict_.allocate(layers_, tower_layers_, inputs_, kPredictChunk, input_size_);
  std::vector<const float*> chunk(inputs.size());
  for (int64_t begin = 0; begin < rows; begin += kPredictChunk) {
    const int64_t n = std::min(kPredictChunk, rows - begin);
    for (size_t j = 0; j < inputs.size(); ++j) chunk[j] = inputs[j] + begin * input_size_;
    const float* logits = forward(chunk, n, predict_);
    for (int64_t r = 0; r < n; ++r) {
      const float* l = logits + r * classes_;
      classes[begin + r] = std::max_element(l, l + classes_) - l;  // the first maximum
    }
  }
}

}  // namespace ilpo::methods
