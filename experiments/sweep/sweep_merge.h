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

MergeResult merge_results(const Sweep& sweep, const std::string& out_dir);

/// A CSV field, quoted when it holds a comma, quote or newline.
std::string csv_field(const std::string& text);

}  // namespace ilpo::sweep
