// Timing of one step-1 gradient step at CartPole sizes (4 dims, |Z| = 2, batch 32, 1 thread).
// Hidden: run with `test_core "[.bench]"`. Each variant runs rounds of 1000 steps, interleaved
// with the others so that load from other processes hits all of them alike; the minimum and the
// median round are reported, in wall-clock and in this thread's CPU time. Run it as the Python
// reference is run, with OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 in the environment: OpenBLAS
// sizes its thread pool when it loads, and a pool of two costs these small products 25-50% even
// after set_torch_threads(1) has told it to use one.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>

#include <torch/torch.h>
#include <catch2/catch.hpp>

#include "ilpo/common/seeding.h"
#include "ilpo/methods/ilpo/step1_trainer.h"

using namespace ilpo;

namespace {

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

nets::LatentModel cartpole_model(bool split) {
  torch::manual_seed(0);
  nets::LatentModelOptions o;
  o.observation_shape = {4};
  o.latents = 2;
  o.split_first_layer = split;
  return nets::LatentModel(o);
}

struct Variant {
  std::string name;
  std::function<void(const torch::Tensor&, const torch::Tensor&)> step;
  std::vector<double> wall_us, cpu_us;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

TEST_CASE("step-1 gradient step timing at CartPole sizes", "[.bench]") {
  common::set_torch_threads(1);
  const int64_t batch = 32;
  const torch::Tensor s = torch::randn({4096, 4});
  const torch::Tensor d = 0.1 * torch::randn({4096, 4});

  methods::Step1Trainer split(cartpole_model(true), methods::Step1Options{});
  methods::Step1Trainer concat(cartpole_model(false), methods::Step1Options{});
  // What a direct port of bench/ref_ilpo_step1.py gets: autograd through every elementwise op
  // and LibTorch's per-parameter Adam.
  nets::LatentModel plain_model = cartpole_model(false);
  torch::optim::Adam plain_adam(plain_model->parameters(),
                                torch::optim::AdamOptions(2e-4).betas({0.5, 0.999}));
  auto plain_step = [&](const torch::Tensor& x, const torch::Tensor& t) {
    const auto out = plain_model->forward(x);
    const torch::Tensor err = (out.deltas - t.unsqueeze(1)).pow(2).sum(-1);
    const torch::Tensor p = torch::softmax(out.logits, -1);
    const torch::Tensor expectation = (p.unsqueeze(-1) * out.deltas.detach()).sum(1);
    const torch::Tensor loss =
        std::get<0>(err.min(1)).mean() + (expectation - t).pow(2).sum(-1).mean();
    plain_adam.zero_grad();
    loss.backward();
    plain_adam.step();
  };
  std::vector<Variant> variants{
      {"ilpo Step1Trainer, split first layer (default)",
       [&](auto& x, auto& t) { split.step(x, t); },
       {},
       {}},
      {"ilpo Step1Trainer, concatenated first layer",
       [&](auto& x, auto& t) { concat.step(x, t); },
       {},
       {}},
      {"plain LibTorch port of ref_ilpo_step1.py", plain_step, {}, {}},
  };
  const int rounds = 7, steps = 1000;
  for (int r = -1; r < rounds; ++r) {  // round -1 warms up
    for (auto& v : variants) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = thread_cpu_seconds();
      for (int i = 0; i < steps; ++i) {
        const torch::Tensor idx = torch::randint(0, 4096, {batch}, torch::kInt64);
        v.step(s.index_select(0, idx), d.index_select(0, idx));
      }
      if (r < 0) continue;
      v.cpu_us.push_back(1e6 * (thread_cpu_seconds() - c0) / steps);
      v.wall_us.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() /
          steps);
    }
  }
  // Whole epochs through Step1Trainer::fit (shuffling and batching included), 32,000 rows.
  data::Transitions train;
  train.states = torch::randn({32000, 4});
  train.next_states = train.states + 0.1 * torch::randn({32000, 4});
  methods::Step1Options fit_options;
  fit_options.epochs = 3;
  methods::Step1Trainer fitter(cartpole_model(true), fit_options);
  std::vector<double> epoch_us;
  fitter.fit(train, {}, [&](const methods::Step1EpochStats& e) {
    epoch_us.push_back(1e6 * e.seconds / static_cast<double>(32000 / 32));
  });
  std::printf(
      "step1 dims=4 latents=2 batch=32 threads=1 %-48s wall us/step min %7.1f median %7.1f\n",
      "Step1Trainer::fit, per step of an epoch",
      *std::min_element(epoch_us.begin(), epoch_us.end()), median(epoch_us));

  for (const auto& v : variants) {
    std::printf(
        "step1 dims=4 latents=2 batch=32 threads=1 %-48s wall us/step min %7.1f median %7.1f"
        " | cpu min %7.1f median %7.1f\n",
        v.name.c_str(), *std::min_element(v.wall_us.begin(), v.wall_us.end()), median(v.wall_us),
        *std::min_element(v.cpu_us.begin(), v.cpu_us.end()), median(v.cpu_us));
    CHECK(median(v.wall_us) > 0.0);
  }
}
