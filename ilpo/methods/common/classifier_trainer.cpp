#include "ilpo/methods/common/classifier_trainer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <torch/torch.h>

#include "base/input_error.h"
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

}  // namespace

ClassifierTrainer::ClassifierTrainer(std::vector<torch::Tensor> parameters, LogitsFunction logits,
                                     ClassifierTrainerOptions options)
    : logits_(std::move(logits)), options_(options), rng_(options.seed) {
  if (options_.batch_size < 1) throw InputError("classifier: batch_size must be >= 1");
  optimizer_ = std::make_unique<common::FlatAdam>(std::move(parameters), options_.adam);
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
      shuffled_labels = labels.index_select(0, perm);
    }
    const int64_t begin = slot * batch;
    const torch::Tensor loss = torch::nn::functional::cross_entropy(
        logits_(rows_of(shuffled, begin, batch)), shuffled_labels.narrow(0, begin, batch));
    optimizer_->zero_grad();
    loss.backward();
    optimizer_->step();
    loss_sum += loss.detach();
  }
  const double mean = loss_sum.item<double>() / static_cast<double>(updates);
  require_finite(mean, what);
  return mean;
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
