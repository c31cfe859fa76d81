#include "ilpo/methods/ilpo/outcome_memory.h"

#include <algorithm>
#include <stdexcept>

namespace ilpo::methods {

OutcomeMemory::OutcomeMemory(int num_actions, int64_t embedding_size, double radius,
                             double good_cost)
    : num_actions_(num_actions),
      embedding_size_(embedding_size),
      radius_(radius),
      good_cost_(good_cost) {
  if (num_actions < 1 || embedding_size < 1 || !(radius >= 0.0))
    throw std::invalid_argument("OutcomeMemory: needs actions, an embedding and a radius >= 0");
}

void OutcomeMemory::add(const float* embedding, int action, float cost) {
  if (action < 0 || action >= num_actions_)
    throw std::out_of_range("OutcomeMemory::add: action out of range");
  embeddings_.insert(embeddings_.end(), embedding, embedding + embedding_size_);
  actions_.push_back(action);
  costs_.push_back(cost);
}

int64_t OutcomeMemory::fitting_rows() const {
  return std::count_if(costs_.begin(), costs_.end(), [this](float cost) { return fits(cost); });
}

OutcomeMemory::Neighbourhood OutcomeMemory::neighbourhood(const float* embedding) const {
  Neighbourhood n{std::vector<double>(static_cast<size_t>(num_actions_), 0.0),
                  std::vector<int64_t>(static_cast<size_t>(num_actions_), 0)};
  for (size_t row = 0; row < actions_.size(); ++row) {
    const float* e = embeddings_.data() + static_cast<int64_t>(row) * embedding_size_;
    double d = 0.0;
    for (int64_t k = 0; k < embedding_size_; ++k) {
      const double diff = static_cast<double>(e[k]) - static_cast<double>(embedding[k]);
      d += diff * diff;
    }
    if (d > radius_) continue;
    const auto a = static_cast<size_t>(actions_[row]);
    n.cost_sum[a] += costs_[row];
    ++n.tries[a];
  }
  return n;
}

bool OutcomeMemory::has_untried(const float* embedding) const {
  const std::vector<int64_t> tries = neighbourhood(embedding).tries;
  return std::find(tries.begin(), tries.end(), 0) != tries.end();
}

int OutcomeMemory::choose(const float* embedding, const float* parametric_scores) const {
  const Neighbourhood n = neighbourhood(embedding);
  int best_known = -1, best_untried = -1;
  double best_cost = 0.0;
  for (int a = 0; a < num_actions_; ++a) {
    const auto i = static_cast<size_t>(a);
    if (n.tries[i] == 0) {
      if (best_untried < 0 || parametric_scores[a] > parametric_scores[best_untried])
        best_untried = a;
      continue;
    }
    const double mean = n.cost_sum[i] / static_cast<double>(n.tries[i]);
    if (best_known < 0 || mean < best_cost) best_known = a, best_cost = mean;
  }
  if (best_known < 0) return best_untried;  // nothing known here: the parametric policy's action
  if (fits(best_cost) || best_untried < 0) return best_known;
  return best_untried;
}

}  // namespace ilpo::methods
