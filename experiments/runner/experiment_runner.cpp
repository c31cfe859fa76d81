#include "experiments/runner/experiment_runner.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include <unistd.h>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "envs/random.h"
#include "envs/registry.h"
#include "experiments/runner/dataset_memo.h"
#include "experiments/runner/evaluation_protocol.h"
#include "experiments/runner/interrupt.h"
#include "experiments/runner/joint_offline_stage.h"
#include "experiments/runner/method_factory.h"
#include "experiments/runner/phase_times.h"
#include "experiments/runner/progress_line.h"
#include "experiments/runner/reference_returns.h"
#include "experiments/runner/run_demonstrations.h"
#include "experiments/runner/run_record.h"
#include "ilpo/common/allocation_policy.h"
#include "ilpo/data/file_lock.h"
#include "ilpo/eval/greedy_eval.h"
#include "ilpo/methods/divergence.h"
#include "ilpo/seed_streams.h"

namespace ilpo::runner {

namespace {

namespace fs = std::filesystem;

using seed_streams::kEvalEnvs;
using seed_streams::kEvalRandomActions;
using seed_streams::kTrainEnv;

/// Held while a run writes its results directory (a sweep's own lock there is running.lock).
constexpr const char* kRunLockFile = "run.lock";

using Clock = std::chrono::steady_clock;

bool contains(const std::vector<uint64_t>& seeds, uint64_t seed) {
  return std::find(seeds.begin(), seeds.end(), seed) != seeds.end();
}

std::string seed_dir(const std::string& out_dir, uint64_t seed) {
  return (fs::path(out_dir) / ("seed_" + std::to_string(seed))).string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The file a method saves its offline phase in, in each seed's folder; empty when it saves none.
std::string offline_file(const config::ExperimentConfig& config, const std::string& out_dir,
                         uint64_t seed) {
  const std::string& name = config.registration->offline_checkpoint_file;
  return name.empty() ? "" : (fs::path(seed_dir(out_dir, seed)) / name).string();
}

/// What a seed's run needs from the experiment around it.
struct SeedHooks {
  std::string resumed_offline;          ///< resume: this seed's own saved offline phase, to load
  std::string shared_offline;           ///< another run's or seed's offline phase, to load
  std::function<void()> offline_saved;  ///< after the offline checkpoint is on disk
  std::function<void(const std::vector<CurveRow>&)> rows_changed;  ///< flush curves.csv
  PhaseTimes* phases = nullptr;                                    ///< where the seed's time goes
};

std::vector<CurveRow> run_one_seed(const config::ExperimentConfig& base_config,
                                   const envs::VectorEnv::Factory& make,
                                   const RunDemonstrations& demos, uint64_t seed,
                                   const std::string& out_dir, std::vector<CurveRow>& all_rows,
                                   const SeedHooks& hooks) {
  const auto start = Clock::now();
  const std::string run_dir = seed_dir(out_dir, seed);
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  if (ec) throw InputError(run_dir + ": cannot create: " + ec.message());
  const config::ExperimentConfig& config = base_config;
  auto train_env = make();
  auto method = make_method(config, train_env->spec(), demos, seed);
  // Throwing out of the offline phase is safe: the half-trained method is discarded with its
  // seed.
  method->set_offline_progress([] { throw_if_interrupted(); });
  const std::string& load =
      hooks.resumed_offline.empty() ? hooks.shared_offline : hooks.resumed_offline;
  if (!load.empty()) method->load_offline_from(load);
  PhaseTimes& phases = *hooks.phases;
  throw_if_interrupted();
  {
    const auto timed = phases.measure(Phase::Offline);
    method->train_offline();
  }
  throw_if_interrupted();
  const std::string saved = offline_file(config, out_dir, seed);
  if (hooks.resumed_offline.empty() && !saved.empty()) {
    // Saved now, so that an interrupted online phase resumes without the offline one again.
    const auto timed = phases.measure(Phase::Writing);
    method->save_offline(saved);
    hooks.offline_saved();
  }

  std::vector<CurveRow> rows;
  const uint64_t eval_seed = envs::derive_seed(seed, kEvalEnvs);
  auto evaluate = [&](int64_t interactions) {
    eval::GreedyEvalResult result, greedy;
    const int greedy_episodes = config.schedule.greedy_eval_episodes;
    {
      const auto timed = phases.measure(Phase::Evaluation);
      // Each evaluation draws its random actions (schedule.eval_epsilon) from its own stream.
      const uint64_t random_actions = envs::derive_seed(envs::derive_seed(seed, kEvalRandomActions),
                                                        static_cast<uint64_t>(interactions));
      result =
          eval::evaluate_greedy(*method, make,
                                evaluation_options(config.schedule, config.schedule.eval_episodes,
                                                   eval_seed, random_actions));
      // The second protocol starts its copies from the same seeds, so the two differ only in
      // the random actions and the step cap; when the run's own protocol is that one already,
      // its result is the second one's.
      if (greedy_episodes > 0)
        greedy =
            greedy_protocol(config.schedule) && greedy_episodes == config.schedule.eval_episodes
                ? result
                : eval::evaluate_greedy(*method, make,
                                        greedy_evaluation_options(greedy_episodes, eval_seed));
    }
    methods::require_finite(
        result.mean, "the evaluation return at " + std::to_string(interactions) + " interactions");
    if (greedy_episodes > 0)
      methods::require_finite(greedy.mean, "the greedy evaluation return at " +
                                               std::to_string(interactions) + " interactions");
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
    if (greedy_episodes > 0) {
      row.metrics.push_back({"greedy_return_mean", greedy.mean});
      row.metrics.push_back({"greedy_return_std", greedy.std});
    }
    rows.push_back(row);
    all_rows.push_back(row);
    {
      const auto timed = phases.measure(Phase::Writing);
      hooks.rows_changed(all_rows);
    }
    const std::string greedy_text =
        greedy_episodes > 0 ? fmt::format(" (greedy {:.2f} ± {:.2f})", greedy.mean, greedy.std)
                            : "";
    spdlog::info("{} seed {} interactions {:>5}: return {:8.2f} ± {:.2f}{}", config.method, seed,
                 interactions, result.mean, result.std, greedy_text);
  };

  const int64_t budget = method->learns_online() ? config.schedule.interactions : 0;
  envs::StepResult result;
  envs::Observation observation = train_env->reset(envs::derive_seed(seed, kTrainEnv));
  ProgressLine progress(config.method + " seed " + std::to_string(seed), budget, "interactions");
  int64_t train_episodes = 0;  // ended in the online phase
  for (int64_t t = 0; t < budget; ++t) {
    throw_if_interrupted();
    if (t % config.schedule.eval_every == 0) {
      evaluate(t);
      if (config.schedule.reset_at_eval && t > 0) {
        ++train_episodes;
        train_env->reset(std::nullopt, observation);
      }
    }
    progress.update(t, "return " + std::to_string(static_cast<int>(rows.back().return_mean)));
    const auto timed = phases.measure(Phase::Online);
    const int action = method->act_online(*train_env, observation);
    train_env->step(action, result);
    // A shorter training episode is a truncation like the env's own time limit.
    if (config.schedule.train_episode_steps > 0 &&
        train_env->elapsed_steps() >= config.schedule.train_episode_steps && !result.terminated)
      result.truncated = true;
    method->observe_online({observation, action, result});
    // After observe_online, which must see the env's own ending, not the method's request.
    if (method->ends_training_episode()) result.truncated = true;
    if (result.terminated || result.truncated) {
      ++train_episodes;
      train_env->reset(std::nullopt, observation);
    } else
      observation = result.observation;
  }
  throw_if_interrupted();
  // The final point; methods that do not learn online get a flat curve with the same x-axis.
  if (method->learns_online()) {
    evaluate(budget);
    progress.finish(budget, "return " + std::to_string(static_cast<int>(rows.back().return_mean)));
    spdlog::info("{} seed {}: online-phase episodes ended: {}", config.method, seed,
                 train_episodes);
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
    const auto timed = phases.measure(Phase::Writing);
    hooks.rows_changed(all_rows);
  }
  {
    const auto timed = phases.measure(Phase::Writing);
    method->save_checkpoint(run_dir);
  }
  return rows;
}

/// Throws InputError unless `dir` is a directory this process can write, or can be created:
/// its nearest existing ancestor must then be a writable directory.
void check_writable_directory(const std::string& dir) {
  fs::path existing = fs::absolute(dir);
  std::error_code ec;
  while (!fs::exists(existing, ec) && existing.has_parent_path() &&
         existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw InputError("--out '" + dir + "': " + existing.string() + " is not a directory");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError("--out '" + dir + "': cannot write in " + existing.string() + ": " +
                     std::strerror(errno));
}

/// What an earlier run into the same directory left that this one may reuse.
struct ResumeState {
  /// Seeds whose saved offline phase (ILPO: ilpo_step1.pt) the earlier run wrote, and it reads.
  std::vector<uint64_t> trusted_step1;
  std::vector<uint64_t> finished;     ///< seeds whose rows below are final
  std::vector<CurveRow> rows;         ///< of the finished seeds only
  std::vector<RunSummary> summaries;  ///< of the finished seeds only
};

/// The files a run writes in its results directory (and nothing else a sweep keeps there).
void remove_run_files(const std::string& out_dir) {
  std::error_code ec;
  for (const char* name : {"config.yaml", "run.json", "curves.csv", "summary.csv"})
    fs::remove(fs::path(out_dir) / name, ec);
  for (const auto& entry : fs::directory_iterator(out_dir, ec))
    if (entry.is_directory() && entry.path().filename().string().rfind("seed_", 0) == 0)
      fs::remove_all(entry.path(), ec);
}

ResumeState find_resumable(const std::string& out_dir, const config::ExperimentConfig& config,
                           const std::string& resolved_yaml, const RunRecord& fresh,
                           bool overwrite) {
  ResumeState state;
  const std::string record_path = (fs::path(out_dir) / "run.json").string();
  const auto old = read_run_record(record_path);
  if (!old) return state;
  if (read_text((fs::path(out_dir) / "config.yaml").string()) != resolved_yaml ||
      old->seeds != fresh.seeds || old->dataset_checksum != fresh.dataset_checksum) {
    if (!overwrite)
      throw InputError("--out '" + out_dir + "' holds the results of another config, seeds or " +
                       "dataset (" + record_path + "); choose another --out, or add --overwrite " +
                       "to remove them first");
    spdlog::warn("{}: removing the results of another config, seeds or dataset (--overwrite)",
                 out_dir);
    remove_run_files(out_dir);
    return state;
  }
  for (uint64_t seed : old->step1_saved_seeds) {
    const std::string saved = offline_file(config, out_dir, seed);
    if (saved.empty() || !fs::is_regular_file(saved)) continue;
    // Read once here: a damaged file would otherwise stop this and every later re-run.
    try {
      if (config.registration->check_saved_offline) config.registration->check_saved_offline(saved);
      state.trusted_step1.push_back(seed);
    } catch (const InputError& e) {
      spdlog::warn(
          "seed {}: the offline phase saved by an earlier run cannot be used ({}); training it "
          "again",
          seed, e.what());
    }
  }
  if (old->finished_seeds.empty()) return state;
  try {
    const auto rows = parse_curves_csv(read_text((fs::path(out_dir) / "curves.csv").string()));
    const auto summaries =
        parse_summary_csv(read_text((fs::path(out_dir) / "summary.csv").string()));
    for (uint64_t seed : old->finished_seeds) {
      const auto has_seed = [seed](const auto& r) { return r.seed == seed; };
      if (std::none_of(rows.begin(), rows.end(), has_seed) ||
          std::none_of(summaries.begin(), summaries.end(), has_seed))
        continue;  // the record says finished but the rows are gone: run it again
      state.finished.push_back(seed);
    }
    for (const auto& r : rows)
      if (contains(state.finished, r.seed)) state.rows.push_back(r);
    for (const auto& s : summaries)
      if (contains(state.finished, s.seed)) state.summaries.push_back(s);
    const std::string mismatch = results_mismatch(
        state.rows, state.summaries, config.schedule.interactions, config.schedule.eval_every);
    if (!mismatch.empty()) throw std::runtime_error("curves.csv and summary.csv: " + mismatch);
  } catch (const std::exception& e) {
    spdlog::warn("{}: cannot take over the finished seeds ({}); running them again", out_dir,
                 e.what());
    state.finished.clear();
    state.rows.clear();
    state.summaries.clear();
  }
  return state;
}

}  // namespace

ExperimentResult run_experiment(const config::ExperimentConfig& config,
                                const std::string& resolved_yaml, const std::string& out_dir,
                                const RunContext& context) {
  common::keep_freed_memory_mapped();  // training reallocates the same buffers every step
  const envs::VectorEnv::Factory make = [&config] {
    return envs::make_env(config.env.name, config.env.params);
  };
  const envs::EnvSpec spec = make()->spec();
  // Read here rather than when the seed's step 1 starts, so that a missing or damaged file is
  // refused before any result is written.
  const methods::MethodRegistration& registration = *config.registration;
  if (!config.offline_checkpoint.empty() && registration.check_saved_offline) {
    try {
      registration.check_saved_offline(config.offline_checkpoint);
    } catch (const InputError& e) {
      throw InputError(registration.name + "." + registration.offline_checkpoint_key + ": " +
                       e.what());
    }
  }

  RunRecord record;
  record.started = utc_now_iso8601();
  record.config_path = (fs::path(out_dir) / "config.yaml").string();
  record.source_config_path = context.source_config_path;
  record.overrides = context.overrides;
  record.seeds = config.seeds;
  record.threads = config.common.threads;
  describe_build_and_host(record, config.common.device);

  // One run writes a results directory at a time: two would mix their files. Checked, with
  // whether --out can be written at all, before demonstrations are generated.
  const std::string lock_path = (fs::path(out_dir) / kRunLockFile).string();
  const std::string busy = "--out '" + out_dir + "': another ilpo run is writing it now (" +
                           lock_path + " is locked); wait for it or choose another --out";
  if (data::FileLock::is_held_elsewhere(lock_path)) throw InputError(busy);
  check_writable_directory(out_dir);

  // Load demonstrations before writing anything, so a bad dataset leaves no results behind.
  RunDemonstrations demos;
  PhaseTimes phases;
  // NaN until known: an env without an expert has no expert return to compare with.
  double expert_return = std::numeric_limits<double>::quiet_NaN();
  bool expert_return_known = false;
  if (config.uses_demonstrations()) {
    {
      const auto timed = phases.measure(Phase::Demonstrations);
      demos = load_run_demonstrations(config, spec);
    }
    // The dataset's clean expert return is the greedy protocol's; another one measures its own.
    if (demos.expert_clean_return && greedy_protocol(config.schedule)) {
      expert_return = *demos.expert_clean_return;
      expert_return_known = true;
    }
    record.dataset_id = demos.dataset_id;
    record.dataset_path = demos.dataset_dir;
    record.dataset_checksum = memoized_checksum(demos.dataset_dir);
    const int64_t training = demos.split.train.size();
    if (registration.check_training_set) {
      try {
        registration.check_training_set(config.method_options, training, demos.streamed);
      } catch (const InputError& e) {
        throw InputError((context.source_config_path.empty() ? "the built-in config"
                                                             : context.source_config_path) +
                         ": " + e.what() + " of " + demos.dataset_dir);
      }
    }
    if (demos.streamed)
      spdlog::info(
          "demonstrations {} ({}): training episodes streamed, {} validation transitions "
          "in memory",
          demos.dataset_dir, record.dataset_checksum, demos.split.validation.size());
    else
      spdlog::info("demonstrations {} ({}): {} train / {} validation transitions",
                   demos.dataset_dir, record.dataset_checksum, demos.split.train.size(),
                   demos.split.validation.size());
  }
  throw_if_interrupted();  // nothing written yet: nothing to record

  ResumeState resume = find_resumable(out_dir, config, resolved_yaml, record, context.overwrite);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw InputError("--out '" + out_dir + "': " + ec.message());
  const data::FileLock lock = data::FileLock::try_acquire(lock_path);
  if (!lock.held()) throw InputError(busy);
  const std::string record_path = (fs::path(out_dir) / "run.json").string();
  ilpo::write_file_atomically((fs::path(out_dir) / "config.yaml").string(), resolved_yaml);
  record.step1_saved_seeds = resume.trusted_step1;
  record.finished_seeds = resume.finished;
  ilpo::write_file_atomically(record_path, to_json(record));

  // From here on every way out leaves run.json saying how the run ended.
  auto finish_record = [&](const std::string& status, const std::string& reason) {
    record.status = status;
    record.reason = reason;
    record.ended = utc_now_iso8601();
    try {
      ilpo::write_file_atomically(record_path, to_json(record));
    } catch (const std::exception& e) {
      // On a full disk the temporary copy has no room, but rewriting the old record in place
      // reuses its blocks; a reader that finds it cut off treats the run as unfinished.
      try {
        ilpo::write_file_checked(record_path, to_json(record));
      } catch (const std::exception&) {
        // Reported, but the original error is the one that explains the run's end.
        spdlog::error("{}", e.what());
      }
    }
  };
  ExperimentResult result;
  std::string stage = "the reference returns";  // where a failure happened, for run.json
  try {
    {
      const auto timed = phases.measure(Phase::ReferenceReturns);
      result.random_return = random_reference_return(config);  // once per process
      if (!expert_return_known)
        if (const std::optional<double> r = expert_reference_return(config)) expert_return = *r;
    }
    result.expert_return = expert_return;
    throw_if_interrupted();

    // The offline phase of every seed still to train, at once (ILPO's step-1 ensemble); the
    // seeds below then load it.
    std::vector<uint64_t> have_step1 = resume.finished;
    have_step1.insert(have_step1.end(), resume.trusted_step1.begin(), resume.trusted_step1.end());
    const std::vector<uint64_t> ensemble_seeds = joint_offline_seeds(config, spec, have_step1);
    std::map<uint64_t, std::string> ensemble_diverged;
    if (!ensemble_seeds.empty()) {
      stage = "the offline ensemble of " + std::to_string(ensemble_seeds.size()) + " seeds";
      const auto timed = phases.measure(Phase::Offline);
      ensemble_diverged = train_joint_offline_stage(
          config, spec, demos.split, ensemble_seeds,
          [&](uint64_t seed) { return seed_dir(out_dir, seed); },
          [&](uint64_t seed) {
            resume.trusted_step1.push_back(seed);
            record.step1_saved_seeds.push_back(seed);
          });
      ilpo::write_file_atomically(record_path, to_json(record));
    }

    const std::string curves_path = (fs::path(out_dir) / "curves.csv").string();
    const std::string summary_path = (fs::path(out_dir) / "summary.csv").string();
    for (const uint64_t seed : config.seeds) {
      stage = "seed " + std::to_string(seed);
      if (contains(resume.finished, seed)) {
        for (const auto& row : resume.rows)
          if (row.seed == seed) result.rows.push_back(row);
        for (const auto& s : resume.summaries)
          if (s.seed == seed) result.summaries.push_back(s);
        result.resumed_seeds.push_back(seed);
        spdlog::info("seed {}: finished by an earlier run, rows kept", seed);
        continue;
      }
      if (const auto it = ensemble_diverged.find(seed); it != ensemble_diverged.end())
        throw methods::DivergenceError("offline phase (ensemble): " + it->second);
      SeedHooks hooks;
      if (contains(resume.trusted_step1, seed)) {
        hooks.resumed_offline = offline_file(config, out_dir, seed);
        if (!contains(ensemble_seeds, seed))
          spdlog::info("seed {}: resuming from the offline phase saved by an earlier run", seed);
      }
      hooks.shared_offline = config.offline_checkpoint;
      if (hooks.shared_offline.empty() && config.share_offline && seed != config.seeds.front())
        // The first seed's offline phase (saved by its run) serves every later seed.
        hooks.shared_offline = offline_file(config, out_dir, config.seeds.front());
      hooks.offline_saved = [&, seed] {
        if (fs::is_regular_file(offline_file(config, out_dir, seed)) &&
            !contains(record.step1_saved_seeds, seed)) {
          record.step1_saved_seeds.push_back(seed);
          ilpo::write_file_atomically(record_path, to_json(record));
        }
      };
      hooks.rows_changed = [&](const std::vector<CurveRow>& rows) {
        ilpo::write_file_atomically(curves_path, to_csv(rows));
      };
      hooks.phases = &phases;
      const auto rows = run_one_seed(config, make, demos, seed, out_dir, result.rows, hooks);
      result.summaries.push_back(summarize(rows, result.expert_return, result.random_return));
      spdlog::info("{}", describe(result.summaries.back()));
      const auto timed = phases.measure(Phase::Writing);
      ilpo::write_file_atomically(summary_path, to_csv(result.summaries));
      record.finished_seeds.push_back(seed);
      ilpo::write_file_atomically(record_path, to_json(record));
    }
    // A run whose every seed was taken over still gets complete files.
    ilpo::write_file_atomically(curves_path, to_csv(result.rows));
    ilpo::write_file_atomically(summary_path, to_csv(result.summaries));
  } catch (const Interrupted& e) {
    finish_record("interrupted", std::string(e.what()) + " during " + stage +
                                     "; run the same command again to resume");
    throw;
  } catch (const methods::DivergenceError& e) {
    finish_record("diverged", stage + ": " + e.what());
    throw methods::DivergenceError(record.reason);  // the seed included
  } catch (const std::exception& e) {
    finish_record("failed", stage + ": " + e.what());
    throw;
  }
  // Unlike the error paths above, a finished run whose record cannot be written is a failure.
  record.status = "finished";
  record.ended = utc_now_iso8601();
  record.phase_seconds = phases.seconds();
  ilpo::write_file_atomically(record_path, to_json(record));
  return result;
}

}  // namespace ilpo::runner
