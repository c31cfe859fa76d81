#include "ilpo/methods/ilpo/remap_learner.h"

#include <cmath>
#include <stdexcept>

#include <torch/torch.h>

#include "base/input_error.h"
#include "ilpo/methods/divergence.h"

namespace ilpo::methods {

RemapLearner::RemapLearner(nets::ActionRemap remap, RemapLearnerOptions options)
    : remap_(std::move(remap)), options_(options), rng_(options.seed) {
  if (options_.batch_size < 1) throw InputError("step 2: batch_size must be >= 1");
  optimizer_ = std::make_unique<common::FlatAdam>(remap_->parameters(), options_.adam);
  state_shape_ = remap_->options().observation_shape;
  row_size_ = 1;
  for (int64_t d : state_shape_) row_size_ *= d;
}

void RemapLearner::add(const torch::Tensor& model_state, int64_t latent, int64_t action,
                       double weight) {
  if (!(weight > 0.0) || !std::isfinite(weight))
    throw std::invalid_argument("RemapLearner::add: weight must be positive and finite");
  if (model_state.numel() != row_size_)
    throw std::invalid_argument("RemapLearner::add: state has " +
                                std::to_string(model_state.numel()) + " elements, expected " +
                                std::to_string(row_size_));
  const torch::Tensor row = model_state.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  const float* p = row.data_ptr<float>();
  states_.insert(states_.end(), p, p + row_size_);
  order_.push_back(size());
  latents_.push_back(latent);
  actions_.push_back(action);
  weights_.push_back(static_cast<float>(weight));
  weighted_ = weighted_ || weight != 1.0;
}

std::optional<double> RemapLearner::update() {
  const int64_t n = size(), batch = options_.batch_size;
  if (n < batch) return std::nullopt;
  // Partial Fisher-Yates on a persistent permutation: its first `batch` entries are a uniform
  // sample without replacement whatever order earlier calls left it in.
  batch_rows_.resize(static_cast<size_t>(batch));
  for (int64_t i = 0; i < batch; ++i) {
    const int64_t j = i + rng_.uniform_int(static_cast<int>(n - i));
    std::swap(order_[i], order_[j]);
    batch_rows_[i] = order_[i];
  }
  std::vector<int64_t> shape{n};
  shape.insert(shape.end(), state_shape_.begin(), state_shape_.end());
  const torch::Device device = remap_->parameters().front().device();
  const torch::Tensor rows = torch::from_blob(batch_rows_.data(), {batch}, torch::kInt64);
  const torch::Tensor s =
      torch::from_blob(states_.data(), shape, torch::kFloat32).index_select(0, rows).to(device);
  const torch::Tensor z =
      torch::from_blob(latents_.data(), {n}, torch::kInt64).index_select(0, rows).to(device);
  const torch::Tensor a =
      torch::from_blob(actions_.data(), {n}, torch::kInt64).index_select(0, rows).to(device);
  remap_->train();
  const torch::Tensor logits = remap_->forward(s, z);
  torch::Tensor loss;
  if (weighted_) {
    const torch::Tensor w =
        torch::from_blob(weights_.data(), {n}, torch::kFloat32).index_select(0, rows).to(device);
    const torch::Tensor per_row = torch::cross_entropy_loss(
        logits, a, /*weight=*/{}, at::Reduction::None, /*ignore_index=*/-100);
    loss = (per_row * w).sum() / w.sum();
  } else {
    loss = torch::cross_entropy_loss(logits, a);  // the plain mean, bit for bit as before
  }
  optimizer_->zero_grad();
  loss.backward();
  optimizer_->step();
  ++updates_;
  const double value = loss.item<double>();
  require_finite(value, "ILPO step 2 remap loss (update " + std::to_string(updates_) + ")");
  return value;
}

torch::Tensor RemapLearner::states() const {
  std::vector<int64_t> shape{size()};
  if (size() == 0) {
    shape.insert(shape.end(), state_shape_.begin(), state_shape_.end());
    return torch::empty(shape);
  }
  shape.insert(shape.end(), state_shape_.begin(), state_shape_.end());
  return torch::from_blob(const_cast<float*>(states_.data()), shape, torch::kFloat32).clone();
}

torch::Tensor RemapLearner::latents() const {
  if (size() == 0) return torch::empty({0}, torch::kInt64);
  return torch::from_blob(const_cast<int64_t*>(latents_.data()), {size()}, torch::kInt64).clone();
}

torch::Tensor RemapLearner::actions() const {
  if (size() == 0) return torch::empty({0}, torch::kInt64);
  return torch::from_blob(const_cast<int64_t*>(actions_.data()), {size()}, torch::kInt64).clone();
}

}  // namespace ilpo::methods
