#include "experiments/runner/experiment_runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>

#include <spdlog/spdlog.h>

#include "envs/input_error.h"
#include "envs/random.h"
#include "envs/registry.h"
#include "experiments/runner/atomic_file.h"
#include "experiments/runner/demo_cache.h"
#include "experiments/runner/method_factory.h"
#include "experiments/runner/progress_line.h"
#include "ilpo/data/demo_dataset.h"
#include "ilpo/eval/greedy_eval.h"
#include "ilpo/methods/reference_methods.h"

namespace ilpo::runner {

namespace {

/// Seed streams derived from a run's seed (see envs::derive_seed).
enum SeedStream : uint64_t { kTrainEnv = 1, kEvalEnvs = 2, kReference = 3 };

/// Episodes that pin down the score's two anchors (R_random, R_expert).
constexpr int kReferenceEpisodes = 100;

using Clock = std::chrono::steady_clock;

double reference_return(methods::Method& method, const envs::VectorEnv::Factory& make,
                        uint64_t seed) {
  return eval::evaluate_greedy(method, make, {kReferenceEpisodes, seed, 1}).mean;
}

std::vector<CurveRow> run_one_seed(const config::ExperimentConfig& config,
                                   const envs::VectorEnv::Factory& make,
                                   const data::TransitionSplit& demos, uint64_t seed,
                                   const std::string& out_dir, std::vector<CurveRow>& all_rows) {
  namespace fs = std::filesystem;
  const auto start = Clock::now();
  const std::string run_dir = (fs::path(out_dir) / ("seed_" + std::to_string(seed))).string();
  fs::create_directories(run_dir);
  auto train_env = make();
  auto method = make_method(config, train_env->spec(), demos, seed, run_dir);
  method->train_offline();

  std::vector<CurveRow> rows;
  const uint64_t eval_seed = envs::derive_seed(seed, kEvalEnvs);
  auto evaluate = [&](int64_t interactions) {
    const eval::GreedyEvalResult result =
        eval::evaluate_greedy(*method, make, {config.schedule.eval_episodes, eval_seed, 1});
    CurveRow row;
    row.env = config.env.name;
    row.method = config.method;
    row.seed = seed;
    row.interactions = interactions;
    row.return_mean = result.mean;
    row.return_std = result.std;
    row.episodes = result.episodes;
    row.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    row.metrics = method->metrics();
    rows.push_back(row);
    all_rows.push_back(row);
    write_file_atomically((fs::path(out_dir) / "curves.csv").string(), to_csv(all_rows));
    spdlog::info("{} seed {} interactions {:>5}: return {:8.2f} ± {:.2f}", config.method, seed,
                 interactions, result.mean, result.std);
  };

  const int64_t budget = method->learns_online() ? config.schedule.interactions : 0;
  envs::StepResult result;
  envs::Observation observation = train_env->reset(envs::derive_seed(seed, kTrainEnv));
  ProgressLine progress(config.method + " seed " + std::to_string(seed), budget, "interactions");
  for (int64_t t = 0; t < budget; ++t) {
    if (t % config.schedule.eval_every == 0) evaluate(t);
    progress.update(t, "return " + std::to_string(static_cast<int>(rows.back().return_mean)));
    const int action = method->act_online(*train_env, observation);
    train_env->step(action, result);
    method->observe_online({observation, action, result});
    if (result.terminated || result.truncated)
      train_env->reset(std::nullopt, observation);
    else
      observation = result.observation;
  }
  // The final point; methods that do not learn online get a flat curve with the same x-axis.
  if (method->learns_online()) {
    evaluate(budget);
    progress.finish(budget, "return " + std::to_string(static_cast<int>(rows.back().return_mean)));
  } else {
    evaluate(0);
    const CurveRow first = rows.back();  // a copy: rows grows below
    for (int64_t t = config.schedule.eval_every; t <= config.schedule.interactions;
         t += config.schedule.eval_every) {
      CurveRow copy = first;
      copy.interactions = t;
      rows.push_back(copy);
      all_rows.push_back(copy);
    }
    write_file_atomically((fs::path(out_dir) / "curves.csv").string(), to_csv(all_rows));
  }
  method->save_checkpoint(run_dir);
  return rows;
}

}  // namespace

ExperimentResult run_experiment(const config::ExperimentConfig& config,
                                const std::string& resolved_yaml, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const envs::VectorEnv::Factory make = [&config] {
    return envs::make_env(config.env.name, config.env.params);
  };
  const envs::EnvSpec spec = make()->spec();

  // Load demonstrations before writing anything, so a bad dataset leaves no results behind.
  data::TransitionSplit demos;
  // NaN until known: an env without an expert has no expert return to compare with.
  double expert_return = std::numeric_limits<double>::quiet_NaN();
  bool expert_return_known = false;
  if (method_uses_demonstrations(config.method)) {
    const std::string dataset_dir = resolve_demonstrations(config);
    const data::DemoDataset dataset = data::DemoDataset::load(dataset_dir);
    if (dataset.metadata().env_spec.name != spec.name)
      throw InputError(dataset_dir + ": dataset was recorded on " +
                       dataset.metadata().env_spec.name + ", the config's env is " + spec.name);
    demos = data::split_by_episode(dataset, {config.demos.validation_fraction, config.demos.seed});
    if (dataset.metadata().provenance.expert_clean_return) {
      expert_return = *dataset.metadata().provenance.expert_clean_return;
      expert_return_known = true;
    }
    spdlog::info("demonstrations {}: {} train / {} validation transitions", dataset_dir,
                 demos.train.size(), demos.validation.size());
  }

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError("--out '" + out_dir + "': " + ec.message());
  write_file_atomically((fs::path(out_dir) / "config.yaml").string(), resolved_yaml);

  ExperimentResult result;
  {
    methods::RandomMethod random(spec.num_actions, envs::derive_seed(0, kReference));
    result.random_return = reference_return(random, make, envs::derive_seed(0, kReference));
    const auto experts = envs::expert_names(spec.name);
    const bool expert_exists =
        std::find(experts.begin(), experts.end(), config.demos.expert) != experts.end();
    if (!expert_return_known && expert_exists) {
      methods::ExpertMethod expert(config.demos.expert, spec);
      expert_return = reference_return(expert, make, envs::derive_seed(0, kReference));
    }
    result.expert_return = expert_return;
  }

  for (const uint64_t seed : config.seeds) {
    const auto rows = run_one_seed(config, make, demos, seed, out_dir, result.rows);
    result.summaries.push_back(summarize(rows, result.expert_return, result.random_return));
    spdlog::info("{}", describe(result.summaries.back()));
    write_file_atomically((fs::path(out_dir) / "summary.csv").string(), to_csv(result.summaries));
  }
  return result;
}

}  // namespace ilpo::runner
