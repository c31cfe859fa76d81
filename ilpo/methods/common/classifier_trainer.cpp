#include "ilpo/methods/common/classifier_trainer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include <torch/torch.h>

#include "base/input_error.h"
#include "ilpo/methods/common/dense_classifier_kernel.h"
#include "ilpo/methods/divergence.h"

namespace ilpo::methods {

namespace {

std::vector<torch::Tensor> rows_of(const std::vector<torch::Tensor>& inputs, int64_t begin,
                                   int64_t length) {
  std::vector<torch::Tensor> out;
  out.reserve(inputs.size());
  for (const auto& t : inputs) out.push_back(t.narrow(0, begin, length));
  return out;
}

// Whether the layout's weights and biases are exactly `parameters`, each once: the kernel
// writes their gradients only, so a parameter it misses would be stepped with a stale one.
bool layout_holds_exactly(const nets::DenseClassifierLayout& layout,
                          const std::vector<torch::Tensor>& parameters) {
  std::set<const void*> wanted, seen;
  for (const torch::Tensor& p : parameters) wanted.insert(p.unsafeGetTensorImpl());
  size_t count = 0;
  for (const auto* part : {&layout.tower, &layout.head})
    for (const nets::DenseLayer& l : *part)
      for (const torch::Tensor* t : {&l.weight, &l.bias}) {
        seen.insert(t->unsafeGetTensorImpl());
        ++count;
      }
  return seen == wanted && count == parameters.size();
}

}  // namespace

ClassifierTrainer::ClassifierTrainer(ClassifierNetwork network, ClassifierTrainerOptions options)
    : logits_(std::move(network.logits)), options_(options), rng_(options.seed) {
  if (options_.batch_size < 1) throw InputError("classifier: batch_size must be >= 1");
  const bool layout_fits =
      network.dense && layout_holds_exactly(*network.dense, network.parameters);
  optimizer_ = std::make_unique<common::FlatAdam>(std::move(network.parameters), options_.adam);
  // After the optimiser: it moves the parameters into its buffers, which the kernel binds to.
  if (options_.hand_written_pass && layout_fits && DenseClassifierKernel::supports(*network.dense))
    kernel_ =
        std::make_unique<DenseClassifierKernel>(std::move(*network.dense), options_.batch_size);
}

ClassifierTrainer::~ClassifierTrainer() = default;

std::vector<const float*> ClassifierTrainer::kernel_inputs(
    const std::vector<torch::Tensor>& inputs) const {
  if (!kernel_) return {};
  std::vector<const float*> rows;
  for (const torch::Tensor& t : inputs) {
    if (!t.device().is_cpu() || t.scalar_type() != torch::kFloat32 || !t.is_contiguous() ||
        t.dim() != 2 || t.size(1) != kernel_->input_size() || t.size(0) != inputs[0].size(0))
      return {};
    rows.push_back(t.data_ptr<float>());
  }
  return rows;
}

int64_t ClassifierTrainer::updates_per_pass(int64_t rows) const {
  if (rows <= 0) return 0;
  return std::max<int64_t>(1, rows / options_.batch_size);
}

double ClassifierTrainer::train(const std::vector<torch::Tensor>& inputs,
                                const torch::Tensor& labels, int64_t updates,
                                const std::string& what) {
  const int64_t n = labels.size(0);
  if (updates <= 0 || n == 0) return std::numeric_limits<double>::quiet_NaN();
  const int64_t batch = std::min(options_.batch_size, n);
  const int64_t per_pass = n / batch;
  std::vector<int64_t> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), int64_t{0});
  std::vector<torch::Tensor> shuffled;
  torch::Tensor shuffled_labels;
  // Losses stay on the device and are summed once: no host sync per step.
  torch::Tensor loss_sum = torch::zeros({}, labels.options().dtype(torch::kFloat32));
  double kernel_loss_sum = 0.0;
  const bool kernel = !kernel_inputs(inputs).empty() && labels.device().is_cpu();
  std::vector<const float*> batch_rows(inputs.size());
  for (int64_t step = 0; step < updates; ++step) {
    const int64_t slot = step % per_pass;
    if (slot == 0) {
      for (int64_t i = n - 1; i > 0; --i)  // Fisher-Yates with the project's portable RNG
        std::swap(order[static_cast<size_t>(i)],
                  order[static_cast<size_t>(rng_.uniform_int(static_cast<int>(i + 1)))]);
      const torch::Tensor perm = torch::from_blob(order.data(), {n}, torch::kInt64)
                                     .to(labels.device(), /*non_blocking=*/false, /*copy=*/true);
      // Permute once per pass; each batch is then a contiguous slice, not a gather.
      shuffled.clear();
      for (const auto& t : inputs) shuffled.push_back(t.index_select(0, perm));
      shuffled_labels = labels.index_select(0, perm).to(torch::kInt64).contiguous();
    }
    const int64_t begin = slot * batch;
    if (kernel) {
      for (size_t j = 0; j < shuffled.size(); ++j)
        batch_rows[j] = shuffled[j].data_ptr<float>() + begin * kernel_->input_size();
      kernel_loss_sum +=
          kernel_->train_step(batch_rows, shuffled_labels.data_ptr<int64_t>() + begin, batch);
      optimizer_->step();
      continue;
    }
    const torch::Tensor loss = torch::nn::functional::cross_entropy(
        logits_(rows_of(shuffled, begin, batch)), shuffled_labels.narrow(0, begin, batch));
    optimizer_->zero_grad();
    loss.backward();
    optimizer_->step();
    loss_sum += loss.detach();
  }
  const double mean =
      (kernel ? kernel_loss_sum : loss_sum.item<double>()) / static_cast<double>(updates);
  require_finite(mean, what);
  return mean;
}

torch::Tensor ClassifierTrainer::predict(const std::vector<torch::Tensor>& inputs) {
  const std::vector<const float*> rows = kernel_inputs(inputs);
  if (rows.empty()) return predicted_classes(logits_, inputs);
  const int64_t n = inputs.front().size(0);
  torch::Tensor classes = torch::empty({n}, torch::kInt64);
  kernel_->predict(rows, n, classes.data_ptr<int64_t>());
  return classes;
}

torch::Tensor predicted_classes(const LogitsFunction& logits,
                                const std::vector<torch::Tensor>& inputs, int64_t chunk) {
  torch::NoGradGuard no_grad;
  const int64_t n = inputs.front().size(0);
  std::vector<torch::Tensor> parts;
  for (int64_t begin = 0; begin < n; begin += chunk)
    parts.push_back(logits(rows_of(inputs, begin, std::min(chunk, n - begin))).argmax(1));
  if (parts.empty()) return torch::zeros({0}, inputs.front().options().dtype(torch::kInt64));
  return torch::cat(parts);
}

double agreement(const torch::Tensor& predicted, const torch::Tensor& labels) {
  if (labels.numel() == 0) return std::numeric_limits<double>::quiet_NaN();
  return predicted.to(labels.device()).eq(labels).to(torch::kFloat64).mean().item<double>();
}

}  // namespace ilpo::methods
