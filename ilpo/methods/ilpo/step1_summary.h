#pragma once
/// What step 1 reports per epoch and in the end (no LibTorch here). Step-1 checkpoints store the
/// summary with the model, so a loaded model says how it was trained.

#include <cstdint>
#include <functional>
#include <limits>

#include "ilpo/common/adam_config.h"

namespace ilpo::methods {

/// One epoch's numbers: training losses are means over the epoch's batches.
struct Step1EpochStats {
  int epoch = 0;      ///< 1-based
  int64_t steps = 0;  ///< gradient steps so far
  double l_min = 0.0;
  double l_exp = 0.0;
  double val_l_min = std::numeric_limits<double>::quiet_NaN();  ///< NaN without validation data
  double val_l_exp = std::numeric_limits<double>::quiet_NaN();  ///< NaN without validation data
  double seconds = 0.0;                                         ///< wall time of the epoch
};
using Step1EpochCallback = std::function<void(const Step1EpochStats&)>;

/// What step 1 ran and where it ended; step-1 checkpoints store it with the model.
struct Step1Summary {
  int epochs = 0;
  int64_t steps = 0;
  int64_t batch_size = 0;
  common::AdamConfig adam;
  bool normalize = false;
  uint64_t seed = 0;
  double l_min = std::numeric_limits<double>::quiet_NaN();  ///< last epoch's means
  double l_exp = std::numeric_limits<double>::quiet_NaN();
  double val_l_min = std::numeric_limits<double>::quiet_NaN();
  double val_l_exp = std::numeric_limits<double>::quiet_NaN();
  /// Step 1 trained this many models from different initialisations (IlpoOptions::step1_restarts)
  /// and kept the one with the lowest held-out val_l_min + val_l_exp: restart `restart`
  /// (0-based; restart 0 is the initialisation a single model gets).
  int restarts = 1;
  int restart = 0;
};

}  // namespace ilpo::methods
