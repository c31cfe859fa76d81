#pragma once
/// Learning-curve rows and their CSV form. The first eight columns are fixed
/// (env, method, seed, interactions, return_mean, return_std, episodes, wall_seconds); a method's
/// metrics follow as further columns, in order of first appearance. Columns are only ever added.

#include <cstdint>
#include <string>
#include <vector>

#include "ilpo/methods/method.h"

namespace ilpo::runner {

struct CurveRow {
  std::string env;
  std::string method;
  uint64_t seed = 0;
  int64_t interactions = 0;
  double return_mean = 0.0;
  double return_std = 0.0;
  int episodes = 0;
  double wall_seconds = 0.0;
  std::vector<methods::Metric> metrics;
};

/// The whole CSV text for `rows` (header included).
std::string to_csv(const std::vector<CurveRow>& rows);

/// The fields of one line of the runner's CSV files. They hold plain numbers and names, never
/// quoted, so a comma always separates fields ("a,,b" has an empty middle field).
std::vector<std::string> split_csv_fields(const std::string& line);

/// What one run reached, for the summary line and summary.csv.
struct RunSummary {
  std::string env;
  std::string method;
  uint64_t seed = 0;
  double final_return = 0.0;
  double best_return = 0.0;
  /// First evaluation at or above the expert's return; -1 when never.
  int64_t interactions_to_expert = -1;
  double expert_return = 0.0;  ///< NaN when unknown: then no reach and no score
  double random_return = 0.0;
  double final_score = 0.0;  ///< (R - R_random) / (R_expert - R_random)
};

/// Reads back what to_csv(rows) wrote (a resumed run keeps its finished seeds' rows this way):
/// to_csv(parse_curves_csv(to_csv(rows))) == to_csv(rows). An empty metric cell means the row
/// has no such metric. Throws std::runtime_error naming the line when the text is not such a CSV.
std::vector<CurveRow> parse_curves_csv(const std::string& text);

RunSummary summarize(const std::vector<CurveRow>& rows, double expert_return, double random_return);
std::string to_csv(const std::vector<RunSummary>& summaries);
/// Reads back what to_csv(summaries) wrote; throws std::runtime_error like parse_curves_csv.
std::vector<RunSummary> parse_summary_csv(const std::string& text);
std::string describe(const RunSummary& summary);

/// "" when `rows` and `summaries` are whole results of a run with this schedule: every seed's
/// curve evaluated at 0, eval_every, 2 eval_every, ... and ending at `interactions` (a method
/// that learns online) or at the last multiple of eval_every up to it (one that does not); one
/// summary per seed of the rows and no other, each as summarize() computes it from its rows.
/// Otherwise one line saying what differs. Results cut at a row boundary parse cleanly; this is
/// what finds them.
std::string results_mismatch(const std::vector<CurveRow>& rows,
                             const std::vector<RunSummary>& summaries, int64_t interactions,
                             int64_t eval_every);

}  // namespace ilpo::runner
