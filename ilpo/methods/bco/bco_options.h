#pragma once
/// Every hyperparameter of BCO(α) (Torabi, Warnell, Stone; IJCAI 2018) in one struct (no
/// LibTorch, so the runner's config layer can include it cheaply).

#include <cstdint>
#include <string>
#include <vector>

#include "ilpo/common/adam_config.h"
#include "ilpo/nets/net_kind.h"

namespace ilpo::methods {

struct BcoOptions {
  nets::NetKind net_kind = nets::NetKind::Mlp;  ///< variant of both networks' E_p
  /// Conv: both networks' embedding, the paper's smaller Conv15 -> lrelu -> Conv30 (it found
  /// ILPO's six-level stack overfit for BCO). Empty: ILPO's stack for the resolution.
  std::vector<int64_t> conv_channels{15, 30};

  /// Phase 0 ("pre-demonstration"): this many interactions with uniformly random actions, after
  /// which the inverse model and the policy are trained for the first time. Default: one
  /// iteration's worth, so the first trained policy is evaluated at the runner's first
  /// eval_every (50) mark, like every other method's.
  int64_t pre_interactions = 50;
  /// α|I_pre| in the paper: interactions with the current policy between two retrainings
  /// (the paper's code: 50).
  int64_t steps_per_iteration = 50;
  /// Adam steps per retraining of the inverse model f(a | s, s') and of the policy (the paper's
  /// code: 10,000 each). Both continue from the previous iteration's weights.
  int64_t inverse_updates = 500;
  int64_t policy_updates = 500;
  int64_t batch_size = 32;
  common::AdamConfig adam{1e-3, 0.9, 0.999, 1e-8};  ///< both networks' optimisers
  double epsilon = 0.2;  ///< probability of a uniformly random action after phase 0
  /// Standardise states per dimension by the demonstrations' state mean and std (both networks;
  /// stored in them). Uses demonstration states only, never actions.
  bool normalize = true;

  int threads = 1;  ///< LibTorch intra-op threads (process-wide setting)
  uint64_t seed = 0;
  std::string device = "cpu";  ///< "cpu", "cuda", "cuda:N" or "auto"
};

/// Throws ilpo::InputError naming the first field out of range.
void validate(const BcoOptions& options);

}  // namespace ilpo::methods
