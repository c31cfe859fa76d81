#pragma once
/// Every hyperparameter of behavioural cloning in one struct (no LibTorch, so the runner's config
/// layer can include it cheaply).

#include <cstdint>
#include <string>

#include "ilpo/common/adam_config.h"
#include "ilpo/nets/net_kind.h"

namespace ilpo::methods {

struct BcOptions {
  nets::NetKind net_kind = nets::NetKind::Mlp;  ///< variant of E_p
  int epochs = 10;                              ///< passes over the training demonstrations
  int64_t batch_size = 32;
  /// ILPO's step-1 optimiser (lr 2e-4, beta1 0.5), so the two offline learners compare fairly.
  common::AdamConfig adam{2e-4, 0.5, 0.999, 1e-8};
  /// Standardise states per dimension by the training demonstrations' mean and std (kept in the
  /// policy, so its checkpoint carries them).
  bool normalize = true;

  int threads = 1;  ///< LibTorch intra-op threads (process-wide setting)
  uint64_t seed = 0;
  std::string device = "cpu";  ///< "cpu", "cuda", "cuda:N" or "auto"
};

/// Throws ilpo::InputError naming the first field out of range.
void validate(const BcOptions& options);

}  // namespace ilpo::methods
