// `ilpo bench train`: the speed of learning itself (step-1 gradient steps, step-2 interactions,
// evaluation, the multi-seed ensemble), each figure the median of several repetitions after a
// warm-up, optionally written as JSON records.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <torch/torch.h>
#include <nlohmann/json.hpp>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "envs/random.h"
#include "envs/registry.h"
#include "envs/vector_env.h"
#include "experiments/cli/bench_classifiers.h"
#include "experiments/cli/bench_conv_flops.h"
#include "experiments/cli/bench_subcommands.h"
#include "experiments/cli/bench_timing.h"
#include "ilpo/common/allocation_policy.h"
#include "ilpo/common/build_info.h"
#include "ilpo/common/seeding.h"
#include "ilpo/ensemble/ensemble_benchmark.h"
#include "ilpo/eval/greedy_eval.h"
#include "ilpo/methods/ilpo/ilpo_method.h"
#include "ilpo/methods/ilpo/step1_trainer.h"
#include "ilpo/nets/latent_model.h"

namespace ilpo::cli {

namespace {

using Clock = std::chrono::steady_clock;

/// One figure, as `--json` writes it.
struct Record {
  std::string name, env;
  double value = 0.0;
  std::string unit;
  int threads = 1;
};

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

/// Single-precision GFLOP/s of an m x k by k x n product (median of reps).
double sgemm_gflops(int64_t m, int64_t k, int64_t n, int reps) {
  torch::NoGradGuard no_grad;
  const torch::Tensor a = torch::randn({m, k}), b = torch::randn({k, n});
  torch::Tensor c = torch::empty({m, n});
  const double flops = 2.0 * static_cast<double>(m * k * n);
  const int calls = std::max(1, static_cast<int>(2e9 / flops / 10));  // about 0.1 s per rep
  const double us = median_us_per_call([&] { torch::mm_out(c, a, b); }, calls, reps);
  return flops / us / 1e3;
}

/// One matrix product m x k by k x n.
struct ProductShape {
  int64_t m, k, n;
};

/// The matrix products of one step-1 gradient step: forward and backward of E_p, G for all |Z|
/// latents and π on a batch. A linear layer of `rows` rows, in -> out, costs its forward product
/// and two backward ones (input gradient rows x out . out x in, weight gradient in x rows .
/// rows x out), except E_p's first layer, whose input needs no gradient. `split`: our generator
/// (the decoder's first layer as a state block per row plus a latent block per latent);
/// otherwise the paper's layout, where each of the B x Z rows multiplies the concatenation
/// [E_p(s), latent] (ref_ilpo_step1.py). Elementwise work is not included.
std::vector<ProductShape> step1_products(int64_t dims, int64_t latents, int64_t batch, bool split) {
  const int64_t e_hidden = 128, embedding = 256, latent_embedding = 256, d_hidden = 128;
  const int64_t b = batch, z = latents;
  std::vector<ProductShape> shapes;
  const auto layer = [&](int64_t rows, int64_t in, int64_t out, bool input_grad) {
    shapes.push_back({rows, in, out});
    if (input_grad) shapes.push_back({rows, out, in});
    shapes.push_back({in, rows, out});
  };
  layer(b, dims, e_hidden, false);
  layer(b, e_hidden, embedding, true);
  layer(b, embedding, z, true);
  layer(z, z, latent_embedding, false);
  layer(b * z, d_hidden, dims, true);
  if (split) {
    layer(b, embedding, d_hidden, true);
    layer(z, latent_embedding, d_hidden, true);
  } else {
    layer(b * z, embedding + latent_embedding, d_hidden, true);
  }
  return shapes;
}

/// Their FLOPs, 2 per multiply-add.
double step1_flops(int64_t dims, int64_t latents, int64_t batch, bool split) {
  double f = 0.0;
  for (const ProductShape& p : step1_products(dims, latents, batch, split))
    f += 2.0 * static_cast<double>(p.m * p.k * p.n);
  return f;
}

/// Microseconds for one step's products alone, for `copies` seeds at once (torch::bmm over the
/// stacked operands, as the ensemble computes them; torch::mm for one seed). What the ensemble
/// could reach if every other cost of its step (dispatch, autograd, elementwise, Adam) were free.
double step1_products_us(int64_t copies, int64_t dims, int64_t latents, int64_t batch, int reps) {
  torch::NoGradGuard no_grad;
  struct Operands {
    torch::Tensor a, b, c;
  };
  std::vector<Operands> operands;
  const auto shape = [copies](int64_t rows, int64_t columns) -> std::vector<int64_t> {
    if (copies == 1) return {rows, columns};
    return {copies, rows, columns};
  };
  for (const ProductShape& p : step1_products(dims, latents, batch, true))
    operands.push_back({torch::randn(shape(p.m, p.k)), torch::randn(shape(p.k, p.n)),
                        torch::empty(shape(p.m, p.n))});
  const auto all_products = [&] {
    for (Operands& o : operands) {
      if (copies == 1)
        torch::mm_out(o.c, o.a, o.b);
      else
        torch::bmm_out(o.c, o.a, o.b);
    }
  };
  const int calls = std::max(1, static_cast<int>(2000 / copies));
  return median_us_per_call(all_products, calls, reps);
}

nets::LatentModelOptions model_options(nets::NetKind kind, std::vector<int64_t> shape,
                                       int64_t latents) {
  nets::LatentModelOptions o;
  o.kind = kind;
  o.observation_shape = std::move(shape);
  o.latents = latents;
  return o;
}

/// Microseconds per Step1Trainer::step on random model-coordinate batches.
double step1_step_us(const nets::LatentModelOptions& o, int64_t batch, int steps, int reps,
                     const methods::Step1Options& step1 = {}) {
  torch::manual_seed(0);
  methods::Step1Trainer trainer(nets::LatentModel(o), step1);
  std::vector<int64_t> shape{batch};
  shape.insert(shape.end(), o.observation_shape.begin(), o.observation_shape.end());
  std::vector<torch::Tensor> states, deltas;
  for (int i = 0; i < 8; ++i) {
    states.push_back(torch::randn(shape));
    deltas.push_back(0.1 * torch::randn(shape));
  }
  size_t i = 0;
  return median_us_per_call(
      [&] {
        trainer.step(states[i % 8], deltas[i % 8]);
        ++i;
      },
      steps, reps);
}

/// Random-action transitions of `env_name`, as demonstrations for a method that only needs to
/// exist (step 2 and evaluation figures do not depend on what step 1 learned).
data::TransitionSplit random_demos(const std::string& env_name, int64_t rows) {
  auto env = envs::make_env(env_name);
  const int64_t dims = env->spec().observation_space.shape.at(0);
  envs::Rng rng(7);
  std::vector<float> s, s2;
  envs::StepResult r;
  env->reset(0, r.observation);
  for (int64_t t = 0; t < rows; ++t) {
    const std::vector<float> before = r.observation.values;
    env->step(rng.uniform_int(env->spec().num_actions), r);
    s.insert(s.end(), before.begin(), before.end());
    s2.insert(s2.end(), r.observation.values.begin(), r.observation.values.end());
    if (r.terminated || r.truncated) env->reset(std::nullopt, r.observation);
  }
  data::TransitionSplit split;
  split.train.states = torch::from_blob(s.data(), {rows, dims}, torch::kFloat32).clone();
  split.train.next_states = torch::from_blob(s2.data(), {rows, dims}, torch::kFloat32).clone();
  return split;
}

struct OnlineFigures {
  double interaction_us = 0.0;  ///< act_online + env step + observe_online (label + update)
  double eval_episodes_per_s = 0.0;
  double eval_steps_per_s = 0.0;
  double eval_mean_length = 0.0;
};

OnlineFigures online_figures(const std::string& env_name, const TrainBenchOptions& o) {
  methods::IlpoOptions options;
  options.step1_epochs = 0;  // an untrained step 1 costs the same per interaction
  options.threads = o.threads;
  methods::IlpoMethod method(options, envs::make_env(env_name)->spec(),
                             random_demos(env_name, 256));
  method.train_offline();
  auto env = envs::make_env(env_name);
  envs::StepResult result;
  envs::Observation observation = env->reset(0);
  const auto interact = [&] {
    const int action = method.act_online(*env, observation);
    env->step(action, result);
    method.observe_online({observation, action, result});
    if (result.terminated || result.truncated)
      env->reset(std::nullopt, observation);
    else
      observation = result.observation;
  };
  for (int i = 0; i < 64; ++i) interact();  // fill the replay buffer past one batch
  OnlineFigures f;
  f.interaction_us = median_us_per_call(interact, o.steps, o.reps);

  const int episodes = 10;
  std::vector<double> episode_rates, step_rates, lengths;
  for (int r = -1; r < o.reps; ++r) {
    const auto start = Clock::now();
    const eval::GreedyEvalResult e =
        eval::evaluate_greedy(method, [&] { return envs::make_env(env_name); },
                              {episodes, static_cast<uint64_t>(1000 + r), 1});
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (r < 0) continue;
    double steps = 0;
    for (int len : e.lengths) steps += len;
    episode_rates.push_back(episodes / seconds);
    step_rates.push_back(steps / seconds);
    lengths.push_back(steps / episodes);
  }
  f.eval_episodes_per_s = median(episode_rates);
  f.eval_steps_per_s = median(step_rates);
  f.eval_mean_length = median(lengths);
  return f;
}

/// The conv variant's step-1 step for 3 x size x size images, batch 100, or nothing when the
/// conv networks are not available (make_encoder throws InputError for them). `winners_only`:
/// Step1Options::winners_only_backward.
std::optional<double> conv_step_us(int64_t size, int64_t latents, bool winners_only,
                                   const TrainBenchOptions& o, std::string& why_not) {
  methods::Step1Options step1;
  step1.winners_only_backward = winners_only;
  for (const auto& shape :
       {std::vector<int64_t>{3, size, size}, std::vector<int64_t>{size, size, 3}}) {
    try {
      auto opts = model_options(nets::NetKind::Conv, shape, latents);
      opts.latent_embedding = 120;    // the paper's image networks (as IlpoMethod builds them)
      nets::LatentModel probe(opts);  // throws for unsupported kinds or shapes
      return step1_step_us(opts, 100, std::max(3, o.steps / 30), o.reps, step1);
    } catch (const InputError& e) {
      why_not = e.what();
    }
  }
  return std::nullopt;
}

void write_records(const std::string& path, const std::vector<Record>& records) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : records)
    list.push_back({{"name", r.name},
                    {"env", r.env},
                    {"value", r.value},
                    {"unit", r.unit},
                    {"threads", r.threads}});
  ilpo::write_file_atomically(path, list.dump(2) + "\n");
}

}  // namespace

void bench_train(const TrainBenchOptions& o) {
  if (!o.json.empty()) {  // fail before minutes of measuring, not after
    const auto dir = std::filesystem::absolute(o.json).parent_path();
    if (!std::filesystem::is_directory(dir))
      throw InputError("bench train --json " + o.json + ": directory " + dir.string() +
                       " does not exist");
  }
  common::set_torch_threads(o.threads);
  common::keep_freed_memory_mapped();  // as the experiment runner does for every run
  std::printf("threads: torch intra-op %d, OMP_NUM_THREADS=%s, OPENBLAS_NUM_THREADS=%s\n",
              torch::get_num_threads(), env_or("OMP_NUM_THREADS", "(unset)").c_str(),
              env_or("OPENBLAS_NUM_THREADS", "(unset)").c_str());
  std::printf("blas: %s\n", common::blas_description().c_str());
  std::printf("each figure: median of %d repetitions after one warm-up\n\n", o.reps);
  std::vector<Record> records;
  const auto add = [&](std::string name, std::string env, double value, std::string unit,
                       int threads) {
    records.push_back({std::move(name), std::move(env), value, std::move(unit), threads});
  };

  // The large-product rate every arithmetic bound below divides by.
  const double peak = o.wants("step1") || o.wants("classifiers") || o.wants("conv")
                          ? sgemm_gflops(1024, 1024, 1024, o.reps)
                          : 0.0;
  if (o.wants("step1")) {
    const double small = sgemm_gflops(32, 128, 256, o.reps);
    std::printf("sgemm 1024x1024x1024: %.1f GFLOP/s; 32x128x256 (a step-1 layer): %.1f GFLOP/s\n",
                peak, small);
    add("sgemm_1024_gflops", "", peak, "GFLOP/s", o.threads);
    add("sgemm_32x128x256_gflops", "", small, "GFLOP/s", o.threads);

    std::printf("\n%-16s %5s %4s %12s %10s %14s %14s\n", "step 1 (mlp)", "dims", "|Z|", "us/step",
                "MFLOP", "bound us", "paper-layout");
    for (const std::string name : {"CartPole-v1", "Acrobot-v1", "MountainCar-v0"}) {
      const envs::EnvSpec spec = envs::make_env(name)->spec();
      const int64_t dims = spec.observation_space.shape.at(0), z = spec.num_actions, batch = 32;
      const double us =
          step1_step_us(model_options(nets::NetKind::Mlp, {dims}, z), batch, o.steps, o.reps);
      const double ours = step1_flops(dims, z, batch, true),
                   paper = step1_flops(dims, z, batch, false);
      // The bound: the step's matrix products alone at the measured large-product peak.
      std::printf("%-16s %5lld %4lld %12.1f %10.2f %14.1f %9.1f (%.1f MFLOP)\n", name.c_str(),
                  static_cast<long long>(dims), static_cast<long long>(z), us, ours / 1e6,
                  ours / (peak * 1e3), paper / (peak * 1e3), paper / 1e6);
      add("step1_gradient_step", name, us, "us", o.threads);
      add("step1_mflop", name, ours / 1e6, "MFLOP", o.threads);
      add("step1_arithmetic_bound", name, ours / (peak * 1e3), "us", o.threads);
      add("step1_mflop_paper_layout", name, paper / 1e6, "MFLOP", o.threads);
      add("step1_arithmetic_bound_paper_layout", name, paper / (peak * 1e3), "us", o.threads);
    }
  }

  if (o.wants("classifiers")) {
    std::printf("\n%-18s %-15s %10s %12s %9s %10s %9s %10s\n", "bc / bco (mlp)", "sizes", "us",
                "autograd us", "speed-up", "bound us", "x bound", "MFLOP");
    for (const ClassifierFigure& f : classifier_figures(std::max(50, o.steps), o.reps, peak)) {
      std::printf("%-18s %-15s %10.1f %12.1f %8.2fx %10.1f %8.2fx %10.2f\n", f.name.c_str(),
                  f.env.c_str(), f.us, f.autograd_us, f.autograd_us / f.us, f.bound_us,
                  f.us / f.bound_us, f.mflop);
      add(f.name, f.env, f.us, "us", o.threads);
      add(f.name + "_autograd", f.env, f.autograd_us, "us", o.threads);
      add(f.name + "_arithmetic_bound", f.env, f.bound_us, "us", o.threads);
      add(f.name + "_mflop", f.env, f.mflop, "MFLOP", o.threads);
    }
    std::printf(
        "(updates: batch 32, us per update; bco_relabel: us to label all 45,000 demonstration "
        "transitions)\n");
  }

  if (o.wants("conv")) {
    // |Z| = CoinRun's number of actions, as an ILPO run on it would use.
    const int64_t coinrun_latents = envs::make_env("CoinRun")->spec().num_actions;
    for (const int64_t size : {64, 128}) {
      std::string why_not;
      const std::string label = std::to_string(size) + "x" + std::to_string(size);
      if (const auto us = conv_step_us(size, coinrun_latents, true, o, why_not)) {
        // The reference in the same invocation: back-propagating G over all B x |Z| latents.
        const double full = conv_step_us(size, coinrun_latents, false, o, why_not).value();
        const double flops = conv_step1_flops(size, coinrun_latents, 100, 120);
        const double bound = flops / (peak * 1e3);
        std::printf(
            "step 1 (conv)    %s batch 100, |Z| %lld: %.1f us/step, %.1f GFLOP, bound %.1f us "
            "(%.2fx); %.1f us backpropagating every latent (%.2fx slower)\n",
            label.c_str(), static_cast<long long>(coinrun_latents), *us, flops / 1e9, bound,
            *us / bound, full, full / *us);
        add("step1_gradient_step_conv", label, *us, "us", o.threads);
        add("step1_conv_mflop", label, flops / 1e6, "MFLOP", o.threads);
        add("step1_conv_arithmetic_bound", label, bound, "us", o.threads);
        add("step1_conv_latents", label, static_cast<double>(coinrun_latents), "count", o.threads);
        add("step1_gradient_step_conv_every_latent", label, full, "us", o.threads);
        add("step1_conv_winners_only_speedup", label, full / *us, "x", o.threads);
      } else {
        std::printf("step 1 (conv)    %s: skipped (%s)\n", label.c_str(), why_not.c_str());
      }
    }
  }

  if (o.wants("online")) {
    std::printf("\n%-16s %16s %14s %14s %12s %14s\n", "step 2 / eval", "us/interaction",
                "eval ep/s", "eval steps/s", "ep length", "env steps/s");
    for (const std::string name : {"CartPole-v1", "Acrobot-v1"}) {
      const OnlineFigures f = online_figures(name, o);
      std::vector<double> env_rates;
      for (int r = 0; r < o.reps; ++r) env_rates.push_back(single_env_rate(name, 0.2));
      const double env_rate = median(env_rates);
      std::printf("%-16s %16.1f %14.1f %14.0f %12.1f %14.0f\n", name.c_str(), f.interaction_us,
                  f.eval_episodes_per_s, f.eval_steps_per_s, f.eval_mean_length, env_rate);
      add("step2_interaction", name, f.interaction_us, "us", o.threads);
      add("eval_episodes_per_s", name, f.eval_episodes_per_s, "1/s", o.threads);
      add("eval_steps_per_s", name, f.eval_steps_per_s, "1/s", o.threads);
      add("env_steps_per_s", name, env_rate, "1/s", 1);
    }
    std::printf(
        "(step 2: untrained step 1, epsilon 0.2, one update per interaction; evaluation: "
        "10 greedy episodes batched through one VectorEnv)\n");
  }

  if (o.wants("ensemble") && o.ensemble > 0) {
    ensemble::EnsembleBenchmarkOptions e;
    e.copies = o.ensemble;
    e.steps = std::max(10, o.steps / 2);
    e.reps = o.reps;
    const ensemble::EnsembleThroughput t = ensemble::measure_step1_ensemble_throughput(e);
    // Still on the one thread the throughput ran with.
    const double single_products = step1_products_us(1, 4, 2, 32, o.reps),
                 stacked_products = step1_products_us(o.ensemble, 4, 2, 32, o.reps);
    common::set_torch_threads(o.threads);
    std::printf(
        "\nstep-1 ensemble, CartPole-v1 sizes, %d seeds, seed-steps/s (1 intra-op thread):\n"
        "  ensemble %.0f | sequential %.0f (%.2fx) | two concurrent workers %.0f (%.2fx)"
        " | 2x sequential %.0f (%.2fx)\n",
        o.ensemble, t.ensemble, t.sequential, t.ensemble / t.sequential, t.two_workers,
        t.ensemble / t.two_workers, 2 * t.sequential, t.ensemble / (2 * t.sequential));
    std::printf(
        "  through autograd (fused_mlp_kernel off): batched ensemble %.0f | sequential %.0f; "
        "the ensemble above is %.2fx sequential autograd\n",
        t.ensemble_autograd, t.sequential_autograd, t.ensemble / t.sequential_autograd);
    // The ceiling the products alone set: seed-steps/s if each step cost only its products.
    const double ceiling = 1e6 * static_cast<double>(o.ensemble) / stacked_products;
    std::printf(
        "  matrix products alone: one seed %.0f us/step (%.0f%% of its step); %d seeds through "
        "bmm %.0f us (%.0f us per seed): at most %.0f seed-steps/s, %.2fx sequential\n",
        single_products, 100.0 * single_products * t.sequential / 1e6, o.ensemble, stacked_products,
        stacked_products / static_cast<double>(o.ensemble), ceiling, ceiling / t.sequential);
    const std::string k = std::to_string(o.ensemble);
    add("ensemble" + k + "_products_only_seed_steps_per_s", "CartPole-v1", ceiling, "1/s", 1);
    add("ensemble" + k + "_step1_seed_steps_per_s", "CartPole-v1", t.ensemble, "1/s", 1);
    add("sequential_step1_seed_steps_per_s", "CartPole-v1", t.sequential, "1/s", 1);
    add("two_workers_step1_seed_steps_per_s", "CartPole-v1", t.two_workers, "1/s", 1);
    add("ensemble" + k + "_autograd_step1_seed_steps_per_s", "CartPole-v1", t.ensemble_autograd,
        "1/s", 1);
    add("sequential_autograd_step1_seed_steps_per_s", "CartPole-v1", t.sequential_autograd, "1/s",
        1);
    add("ensemble" + k + "_speedup_vs_sequential_autograd", "CartPole-v1",
        t.ensemble / t.sequential_autograd, "x", 1);
    add("ensemble" + k + "_speedup_vs_sequential", "CartPole-v1", t.ensemble / t.sequential, "x",
        1);
    add("ensemble" + k + "_speedup_vs_two_workers", "CartPole-v1", t.ensemble / t.two_workers, "x",
        1);
  }
  if (!o.json.empty()) {
    write_records(o.json, records);
    std::printf("\nwrote %zu records to %s\n", records.size(), o.json.c_str());
  }
}

}  // namespace ilpo::cli
