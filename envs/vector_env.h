#pragma once
/// N copies of one environment stepped in one call.
///
/// Semantics (same-step auto-reset): when copy i ends (terminated or truncated) during `step`,
/// its reward and flags are those of the ending step, `final_observation(i)` holds the last
/// observation of the ended episode, `episode_return(i)`/`episode_length(i)` hold its totals, and
/// `observations()` already holds the first observation of copy i's next episode (reset without a
/// seed, continuing copy i's RNG stream). Copy i is seeded with `seed + i` by `reset(seed)`.
///
/// With `num_threads > 1` the copies are split into contiguous blocks stepped by worker threads;
/// results do not depend on the thread count.

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "envs/env.h"

namespace ilpo::envs {

struct VectorEnvOptions {
  int num_envs = 1;
  int num_threads = 1;  ///< 1 steps in the calling thread
};

class VectorEnv {
 public:
  using Factory = std::function<std::unique_ptr<Env>()>;
  VectorEnv(const Factory& make, VectorEnvOptions options);
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  const EnvSpec& spec() const { return envs_.front()->spec(); }
  int size() const { return static_cast<int>(envs_.size()); }

  /// Copy i is reset with seed + i; without a seed every copy continues its own RNG stream.
  void reset(std::optional<uint64_t> seed);
  /// `actions` has one entry per copy.
  void step(const std::vector<int>& actions);

  /// Current observations, copy-major: size() x observation size. Float envs fill `values`,
  /// image envs `pixels`.
  const Observation& observations() const { return batch_; }
  const std::vector<double>& rewards() const { return rewards_; }
  const std::vector<uint8_t>& terminated() const { return terminated_; }
  const std::vector<uint8_t>& truncated() const { return truncated_; }
  bool done(int i) const { return terminated_[i] || truncated_[i]; }
  const Observation& final_observation(int i) const { return final_[i]; }
  double episode_return(int i) const { return last_return_[i]; }
  int episode_length(int i) const { return last_length_[i]; }
  Env& env(int i) { return *envs_[i]; }

 private:
  void step_range(int begin, int end, const std::vector<int>& actions);
  void copy_observation(int i, const Observation& obs);
  void run_parallel(const std::function<void(int, int)>& work);
  void worker_loop(int worker);

  std::vector<std::unique_ptr<Env>> envs_;
  std::vector<StepResult> results_;
  Observation batch_;
  std::vector<double> rewards_;
  std::vector<uint8_t> terminated_, truncated_;
  std::vector<Observation> final_;
  std::vector<double> running_return_, last_return_;
  std::vector<int> last_length_;
  int64_t obs_size_ = 0;

  // Worker pool: a generation counter wakes the workers, a countdown tells the caller they are
  // done.
  int num_threads_ = 1;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void(int, int)>* job_ = nullptr;
  uint64_t generation_ = 0;
  int pending_ = 0;
  bool stopping_ = false;
};

}  // namespace ilpo::envs
