#include "ilpo/methods/lapo/vector_quantizer.h"

#include <cmath>
#include <set>
#include <vector>

#include <torch/torch.h>

#include "base/input_error.h"

namespace ilpo::methods {

VectorQuantizerImpl::VectorQuantizerImpl(const VectorQuantizerOptions& options)
    : options_(options) {
  if (options.dim < 1 || options.num_codebooks < 1 || options.dim % options.num_codebooks != 0)
    throw InputError("lapo quantizer: dim must be a positive multiple of num_codebooks");
  if (options.codebook_size < 1) throw InputError("lapo quantizer: codebook_size must be >= 1");
  const double range = 5.0 / static_cast<double>(options.codebook_size);
  torch::Tensor init =
      torch::empty({options.num_codebooks, options.codebook_size, part()}).uniform_(-range, range);
  if (options.ema) {
    codebook_ = register_buffer("codebook", init);
    ema_count_ =
        register_buffer("ema_count", torch::ones({options.num_codebooks, options.codebook_size}));
    ema_sum_ = register_buffer("ema_sum", init.clone());
  } else {
    codebook_ = register_parameter("codebook", init);
  }
}

void VectorQuantizerImpl::set_codebook(const torch::Tensor& values) {
  torch::NoGradGuard no_grad;
  codebook_.copy_(values);
  if (options_.ema) {
    ema_sum_.copy_(values);
    ema_count_.fill_(1.0);
  }
}

torch::Tensor VectorQuantizerImpl::nearest(const torch::Tensor& parts) const {
  // ||x - e||² = ||x||² - 2 x·e + ||e||², per codebook: N x B x M.
  const torch::Tensor x = parts.detach().transpose(0, 1);  // N x B x P
  const torch::Tensor e = codebook_.detach();              // N x M x P
  const torch::Tensor d =
      x.pow(2).sum(2, true) - 2.0 * torch::bmm(x, e.transpose(1, 2)) + e.pow(2).sum(2).unsqueeze(1);
  return d.argmin(2).transpose(0, 1).contiguous();  // B x N
}

void VectorQuantizerImpl::ema_update(const torch::Tensor& parts, const torch::Tensor& indices) {
  torch::NoGradGuard no_grad;
  const int64_t m = options_.codebook_size;
  const double decay = options_.ema_decay, eps = options_.ema_epsilon;
  const torch::Tensor onehot =
      torch::one_hot(indices.transpose(0, 1), m).to(parts.scalar_type());  // N x B x M
  ema_count_.mul_(decay).add_(onehot.sum(1), 1.0 - decay);
  const torch::Tensor n = ema_count_.sum(1, true);
  const torch::Tensor smoothed = (ema_count_ + eps) / (n + static_cast<double>(m) * eps) * n;
  ema_sum_.mul_(decay).add_(torch::bmm(onehot.transpose(1, 2), parts.detach().transpose(0, 1)),
                            1.0 - decay);
  codebook_.copy_(ema_sum_ / smoothed.unsqueeze(2));
}

QuantizerOutput VectorQuantizerImpl::forward(const torch::Tensor& latents) {
  const int64_t b = latents.size(0);
  const torch::Tensor parts = latents.reshape({b, options_.num_codebooks, part()});
  const torch::Tensor indices = nearest(parts);
  const torch::Tensor chosen = lookup(indices);  // differentiable w.r.t. a parameter codebook
  if (options_.ema && is_training()) ema_update(parts, indices);
  QuantizerOutput out;
  out.indices = indices;
  out.commitment_loss = options_.commitment_cost * torch::mse_loss(latents, chosen.detach());
  out.codebook_loss = options_.ema ? torch::zeros({}, latents.options())
                                   : torch::mse_loss(chosen, latents.detach());
  out.quantized = latents + (chosen - latents).detach();
  return out;
}

torch::Tensor VectorQuantizerImpl::lookup(const torch::Tensor& indices) const {
  const int64_t b = indices.size(0), n = options_.num_codebooks;
  // codebook_[k][indices[:, k]] for each k: gather along the entry dimension.
  const torch::Tensor idx =
      indices.transpose(0, 1).unsqueeze(2).expand({n, b, part()});  // N x B x P
  return torch::gather(codebook_, 1, idx).transpose(0, 1).reshape({b, options_.dim});
}

CodeUsage code_usage(const torch::Tensor& indices, int64_t codebook_size) {
  CodeUsage usage;
  const torch::Tensor idx = indices.to(torch::kCPU, torch::kInt64).contiguous();
  const int64_t b = idx.size(0), n = idx.size(1);
  if (b == 0) return usage;
  const int64_t* p = idx.data_ptr<int64_t>();
  std::set<std::vector<int64_t>> tuples;
  double perplexity = 0.0;
  for (int64_t k = 0; k < n; ++k) {
    std::vector<double> counts(static_cast<size_t>(codebook_size), 0.0);
    for (int64_t r = 0; r < b; ++r) counts[static_cast<size_t>(p[r * n + k])] += 1.0;
    double entropy = 0.0;
    for (double c : counts)
      if (c > 0.0) entropy -= c / b * std::log(c / b);
    perplexity += std::exp(entropy);
  }
  for (int64_t r = 0; r < b; ++r) tuples.emplace(p + r * n, p + (r + 1) * n);
  usage.perplexity = perplexity / static_cast<double>(n);
  usage.distinct = static_cast<int64_t>(tuples.size());
  return usage;
}

}  // namespace ilpo::methods
