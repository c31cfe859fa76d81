#pragma once
/// A sweep: one base experiment config crossed with a `sweep:` block, expanded into runs.
///
///   sweep:
///     seeds: 5          # a count N (seeds 0..N-1) or a list; replaces the base config's seeds
///     grid:             # cartesian product; keys are dotted config keys, values YAML lists
///       method: [ilpo, random]
///       ilpo.latent_actions: [1, 2]
///     cases:            # optional list of override maps, each crossed with the whole grid
///       - {env.name: CartPole-v1, ilpo.epochs: 5}
///       - {env.name: Acrobot-v1, ilpo.epochs: 60}
///
/// Expansion order (which is also the order of run indices, shards and merged CSV rows): cases in
/// the order written, then grid points with the first grid key varying slowest (nested loops in
/// declaration order), then seeds. A run's config is the base config (with `--set` applied), then
/// the case's keys, then the grid point's keys, then `seeds: [S]`; a case and the grid may not set
/// the same key. Every key and value is validated with the `ilpo run` schema before anything runs.
/// `--set seeds=...` replaces the block's seeds; without block seeds the base config's are used.
///
/// Run ids are readable and stable: env and method, then `LAST-VALUE` for every other swept key
/// the run sets (LAST the key's last dotted component), then `s<seed>`, joined by "__", with every
/// character outside [A-Za-z0-9._+-] replaced by '_'. When two groups would share an id the full
/// dotted keys are used instead, and if that still collides (the same settings twice) the short
/// ids get the group's index appended ("__g7").

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "experiments/config/config_tree.h"

namespace ilpo::sweep {

/// One key set by a case or a grid point; `where` names its place in the file for errors.
struct Assignment {
  std::string key;
  YAML::Node value;
  std::string where;
};

/// One (case, grid point): the runs of all seeds share it (and, with ilpo.share_step1, step 1).
struct SweepGroup {
  std::string id;
  std::vector<Assignment> assignments;  ///< the case's keys, then the grid point's
};

struct SweepRun {
  size_t index = 0;  ///< position in the expansion order
  size_t group = 0;  ///< index into Sweep::groups
  uint64_t seed = 0;
  std::string id;
  /// The run's value text for each of Sweep::swept_keys; empty where its case leaves a key unset.
  std::vector<std::string> swept_values;
};

struct Sweep {
  std::string source;       ///< the config file
  config::ConfigTree base;  ///< `--set` applied, name filled in
  std::vector<uint64_t> seeds;
  std::vector<std::string> swept_keys;  ///< case keys then grid keys, first appearance order
  std::vector<SweepGroup> groups;
  std::vector<SweepRun> runs;
  std::string resolved_yaml;  ///< the base config with the block (seeds resolved): sweep.yaml
};

/// The most runs one sweep expands to. Each run is a process, a directory and a row group of the
/// merged CSVs; far more than a cluster would run is a typo in a grid, refused before expanding.
inline constexpr size_t kMaxSweepRuns = 100000;

/// Reads `path`, applies `overrides` ("key=value") to the base and expands the block; throws
/// ilpo::InputError (one line: file, line, key, what was expected) for anything invalid,
/// including a sweep of more than kMaxSweepRuns runs.
Sweep load_sweep(const std::string& path, const std::vector<std::string>& overrides);

/// The config tree of one run: base + group assignments + seeds=[seed], named after the run.
config::ConfigTree run_config_tree(const Sweep& sweep, const SweepRun& run);

/// A value as text: a scalar as written, anything else in YAML flow style.
std::string value_text(const YAML::Node& value);

}  // namespace ilpo::sweep
