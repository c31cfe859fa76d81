#include "envs/vector_env.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace ilpo::envs {

VectorEnv::VectorEnv(const Factory& make, VectorEnvOptions options) {
  if (options.num_envs < 1) throw std::invalid_argument("VectorEnv: num_envs must be >= 1");
  for (int i = 0; i < options.num_envs; ++i) envs_.push_back(make());
  const int n = options.num_envs;
  obs_size_ = envs_.front()->spec().observation_space.size();
  results_.resize(n);
  rewards_.assign(n, 0.0);
  terminated_.assign(n, 0);
  truncated_.assign(n, 0);
  final_.resize(n);
  running_return_.assign(n, 0.0);
  last_return_.assign(n, 0.0);
  last_length_.assign(n, 0);
  if (spec().observation_space.dtype == ObsDtype::Float32)
    batch_.values.assign(n * obs_size_, 0.0f);
  else
    batch_.pixels.assign(n * obs_size_, 0);

  num_threads_ = std::max(1, std::min(options.num_threads, n));
  for (int w = 1; w < num_threads_; ++w) workers_.emplace_back([this, w] { worker_loop(w); });
}

VectorEnv::~VectorEnv() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void VectorEnv::copy_observation(int i, const Observation& obs) {
  if (!obs.values.empty())
    std::memcpy(batch_.values.data() + i * obs_size_, obs.values.data(), obs_size_ * sizeof(float));
  else
    std::memcpy(batch_.pixels.data() + i * obs_size_, obs.pixels.data(), obs_size_);
}

void VectorEnv::reset(std::optional<uint64_t> seed) {
  run_parallel([&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const auto copy_seed =
          seed ? std::optional<uint64_t>(*seed + static_cast<uint64_t>(i)) : std::nullopt;
      envs_[i]->reset(copy_seed, results_[i].observation);
      copy_observation(i, results_[i].observation);
      running_return_[i] = 0.0;
      rewards_[i] = 0.0;
      terminated_[i] = truncated_[i] = 0;
    }
  });
}

void VectorEnv::step_range(int begin, int end, const std::vector<int>& actions) {
  for (int i = begin; i < end; ++i) {
    StepResult& r = results_[i];
    envs_[i]->step(actions[i], r);
    rewards_[i] = r.reward;
    terminated_[i] = r.terminated;
    truncated_[i] = r.truncated;
    running_return_[i] += r.reward;
    if (r.terminated || r.truncated) {
      final_[i] = r.observation;
      last_return_[i] = running_return_[i];
      last_length_[i] = envs_[i]->elapsed_steps();
      running_return_[i] = 0.0;
      envs_[i]->reset(std::nullopt, r.observation);
    }
    copy_observation(i, r.observation);
  }
}

void VectorEnv::step(const std::vector<int>& actions) {
  if (static_cast<int>(actions.size()) != size())
    throw std::invalid_argument("VectorEnv::step: got " + std::to_string(actions.size()) +
                                " actions for " + std::to_string(size()) + " envs");
  // Checked here, not in the workers, so a bad action throws in the caller's thread.
  for (int a : actions)
    if (a < 0 || a >= spec().num_actions)
      throw std::out_of_range(spec().name + ": action " + std::to_string(a) + " out of range");
  run_parallel([&](int begin, int end) { step_range(begin, end, actions); });
}

void VectorEnv::run_parallel(const std::function<void(int, int)>& work) {
  if (num_threads_ == 1) {
    work(0, size());
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &work;
    pending_ = num_threads_ - 1;
    ++generation_;
  }
  wake_.notify_all();
  const int block = (size() + num_threads_ - 1) / num_threads_;
  work(0, std::min(block, size()));  // the caller takes block 0
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [&] { return pending_ == 0; });
  job_ = nullptr;
}

void VectorEnv::worker_loop(int worker) {
  uint64_t seen = 0;
  for (;;) {
    const std::function<void(int, int)>* job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      job = job_;
    }
    const int block = (size() + num_threads_ - 1) / num_threads_;
    const int begin = std::min(worker * block, size());
    (*job)(begin, std::min(begin + block, size()));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) finished_.notify_one();
    }
  }
}

}  // namespace ilpo::envs
