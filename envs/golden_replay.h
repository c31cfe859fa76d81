#pragma once
/// Replays a reference trajectory (the CSV format of tests/data/*-v*.csv, recorded from
/// Gymnasium) against an ilpo environment: for every row, set the state, apply the action, and
/// compare the next state, observation, reward and flags. `ilpo envs verify` and the golden tests
/// both use it.

#include <string>

#include "envs/env.h"

namespace ilpo::envs {

struct ReplayTolerance {
  double state = 1e-9;          ///< absolute below 1, relative above
  double observation = 2.5e-7;  ///< about two float32 ulps, absolute below 1, relative above
};

struct ReplayReport {
  int64_t rows = 0;
  double max_state_error = 0.0;  ///< in the tolerance's scaled units (abs or rel)
  double max_observation_error = 0.0;
  int64_t state_mismatches = 0;  ///< rows with any state value beyond tolerance
  int64_t observation_mismatches = 0;
  int64_t reward_mismatches = 0;
  int64_t flag_mismatches = 0;
  int64_t terminations = 0;  ///< rows whose reference step terminated
  int64_t truncations =
      0;  ///< rows whose reference step hit the time limit  ///< terminated or truncated differs
  std::string first_mismatch;  ///< "episode 3 step 17: next_state2 ours ... reference ..."
  bool ok() const {
    return rows > 0 && state_mismatches == 0 && observation_mismatches == 0 &&
           reward_mismatches == 0 && flag_mismatches == 0;
  }
};

/// Throws ilpo::InputError when the file is missing or malformed, or its columns do not fit env.
ReplayReport replay_reference_csv(Env& env, const std::string& csv_path,
                                  const ReplayTolerance& tolerance = {});

}  // namespace ilpo::envs
