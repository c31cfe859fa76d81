#include "ilpo/ensemble/ensemble_benchmark.h"

#include <algorithm>
#include <chrono>
#include <thread>
#include <vector>

#include <torch/torch.h>

#include "ilpo/common/seeding.h"
#include "ilpo/ensemble/step1_ensemble_trainer.h"
#include "ilpo/methods/ilpo/step1_trainer.h"

namespace ilpo::ensemble {
namespace {

using Clock = std::chrono::steady_clock;

nets::LatentModel make_model(const EnsembleBenchmarkOptions& o, uint64_t seed) {
  torch::manual_seed(seed);
  nets::LatentModelOptions m;
  m.observation_shape = {o.dims};
  m.latents = o.latents;
  return nets::LatentModel(m);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Model-coordinate batches, drawn once so that the figures time the steps only.
struct Batches {
  std::vector<torch::Tensor> states, deltas;
};

Batches make_batches(int64_t copies, int64_t batch, int64_t dims, int count) {
  Batches b;
  for (int i = 0; i < count; ++i) {
    b.states.push_back(torch::randn({copies, batch, dims}));
    b.deltas.push_back(0.1 * torch::randn({copies, batch, dims}));
  }
  return b;
}

void run_single(methods::Step1Trainer& trainer, const Batches& b, int steps) {
  for (int i = 0; i < steps; ++i) {
    const size_t j = static_cast<size_t>(i) % b.states.size();
    trainer.step(b.states[j][0], b.deltas[j][0]);
  }
}

}  // namespace

EnsembleThroughput measure_step1_ensemble_throughput(const EnsembleBenchmarkOptions& o) {
  common::set_torch_threads(1);
  const int distinct = 16;  // distinct batches cycled through
  const Batches single = make_batches(1, o.batch, o.dims, distinct);
  const Batches stacked = make_batches(o.copies, o.batch, o.dims, distinct);

  std::vector<nets::LatentModel> models;
  std::vector<uint64_t> shuffle;
  for (int64_t k = 0; k < o.copies; ++k) {
    models.push_back(make_model(o, static_cast<uint64_t>(k)));
    shuffle.push_back(static_cast<uint64_t>(k));
  }
  Step1EnsembleTrainer ensemble(models, methods::Step1Options{}, shuffle);
  methods::Step1Trainer first(make_model(o, 100), methods::Step1Options{});
  methods::Step1Trainer second(make_model(o, 101), methods::Step1Options{});

  std::vector<double> ensemble_rate, sequential_rate, two_worker_rate;
  for (int rep = -1; rep < o.reps; ++rep) {  // rep -1 warms up
    auto start = Clock::now();
    for (int i = 0; i < o.steps; ++i) {
      const size_t j = static_cast<size_t>(i) % stacked.states.size();
      ensemble.step(stacked.states[j], stacked.deltas[j]);
    }
    const double ensemble_s = std::chrono::duration<double>(Clock::now() - start).count();

    start = Clock::now();
    run_single(first, single, o.steps);
    const double sequential_s = std::chrono::duration<double>(Clock::now() - start).count();

    start = Clock::now();
    std::thread worker([&] { run_single(second, single, o.steps); });
    run_single(first, single, o.steps);
    worker.join();
    const double two_worker_s = std::chrono::duration<double>(Clock::now() - start).count();
    if (rep < 0) continue;
    ensemble_rate.push_back(static_cast<double>(o.copies * o.steps) / ensemble_s);
    sequential_rate.push_back(static_cast<double>(o.steps) / sequential_s);
    two_worker_rate.push_back(2.0 * static_cast<double>(o.steps) / two_worker_s);
  }
  return {median(ensemble_rate), median(sequential_rate), median(two_worker_rate)};
}

}  // namespace ilpo::ensemble
