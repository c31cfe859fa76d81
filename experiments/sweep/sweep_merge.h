#pragma once
/// The merged results of a sweep: DIR/curves.csv and DIR/summary.csv, built from the finished
/// runs only (those whose completion record says ok), in expansion order. Columns: `run`, then one
/// per swept key (dotted name, declaration order; empty where a run's case leaves it unset), then
/// the runner's columns unchanged, metric columns being the union over runs in order of first
/// appearance (empty where a run lacks one). Rebuilt from scratch under DIR/merge.lock and
/// written atomically, so concurrent shards and a kill at any moment leave a consistent file.

#include <string>

#include "experiments/sweep/sweep_spec.h"

namespace ilpo::sweep {

struct MergeResult {
  size_t runs = 0;  ///< finished runs merged
  size_t curve_rows = 0;
};

/// With `verify`, throws ilpo::InputError naming the run and the file when a finished run's
/// results are damaged (see damaged_results). `ilpo sweep` checks every finished run once when it
/// starts (and redoes damaged ones), so its merges after each run pass false: re-reading every
/// run's config and CSVs after each of N runs would cost O(N^2) file parses.
MergeResult merge_results(const Sweep& sweep, const std::string& out_dir, bool verify = true);

/// "" when the finished run in `run_dir` has whole results: curves.csv and summary.csv present,
/// every row complete and numeric, and the summary what the curves give
/// (runner::results_mismatch). Otherwise one line naming the file and what is wrong.
std::string damaged_results(const std::string& run_dir);

/// A CSV field, quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& text);

}  // namespace ilpo::sweep
