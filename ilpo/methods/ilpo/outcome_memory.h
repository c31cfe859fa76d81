#pragma once
/// Step 2's memory of what each real action did at the states the agent has been in, and the
/// acting rule that uses it (`ilpo.outcome_memory`).
///
/// The paper's remap π_ξ(a | z, s) must learn, from a few hundred rows of the agent's own
/// behaviour, which action produces each latent at each state. Where latents mean different
/// actions at different states (CoinRun: README), it generalises the action the greedy policy
/// repeats, and a seed whose initial remap favours standing still never learns to move. The
/// memory instead keeps, for every transition, how well its outcome fits the latent policy:
///
///   cost(s, a) = Σ_z π(z|s) log(1 + d(s', z)),
///
/// d being the label distance from the outcome s' to latent z's prediction (the rule
/// `ilpo labels --oracle expected` plays with). At a state within `radius` of states in the
/// memory, the action with the lowest mean cost there is taken when its cost is as low as
/// `good_cost`, a typical demonstrator transition's. Otherwise an action not yet tried there is
/// taken, the one the parametric policy ranks highest: untried actions are valued optimistically
/// at `good_cost` ("optimism in the face of uncertainty"), so each state's actions are tried only
/// until one fits. With every action tried, the best one is taken; with none, the parametric
/// policy's. Both thresholds come from the validation demonstrations (IlpoMethod). No reward is
/// used.
///
/// Memory grows by one row per interaction (embedding size floats) and each query scans every
/// row: at step 2's scale (10^3 rows of 480 floats at 64 x 64) that is about 0.5 M multiply-adds.

#include <cstdint>
#include <vector>

namespace ilpo::methods {

class OutcomeMemory {
 public:
  /// `radius`: the squared embedding distance within which two states count as the same;
  /// `good_cost`: the cost at or below which a known action is taken without trying others.
  OutcomeMemory(int num_actions, int64_t embedding_size, double radius, double good_cost);

  /// Records that `action` at the state with this embedding (embedding_size floats) had `cost`.
  void add(const float* embedding, int action, float cost);

  /// The action at the state with this embedding, given the parametric policy's scores for each
  /// action (higher is better).
  int choose(const float* embedding, const float* parametric_scores) const;

  /// Whether some action has not been tried within `radius` of the state with this embedding.
  bool has_untried(const float* embedding) const;

  int num_actions() const { return num_actions_; }
  int64_t embedding_size() const { return embedding_size_; }
  double radius() const { return radius_; }
  double good_cost() const { return good_cost_; }
  /// Whether an outcome of this cost fitted the latent policy as well as a typical demonstration.
  bool fits(double cost) const { return cost <= good_cost_; }
  int64_t size() const { return static_cast<int64_t>(actions_.size()); }
  /// Rows whose cost fits(): transitions that fitted the latent policy.
  int64_t fitting_rows() const;
  /// The rows, row-major: size() x embedding_size(), and size() actions and costs.
  const std::vector<float>& embeddings() const { return embeddings_; }
  const std::vector<int>& actions() const { return actions_; }
  const std::vector<float>& costs() const { return costs_; }

 private:
  /// Per action, the summed cost and the number of rows within `radius` of an embedding.
  struct Neighbourhood {
    std::vector<double> cost_sum;
    std::vector<int64_t> tries;
  };
  Neighbourhood neighbourhood(const float* embedding) const;

  int num_actions_;
  int64_t embedding_size_;
  double radius_, good_cost_;
  std::vector<float> embeddings_, costs_;
  std::vector<int> actions_;
};

}  // namespace ilpo::methods
