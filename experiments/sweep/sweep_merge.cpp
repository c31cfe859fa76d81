#include "experiments/sweep/sweep_merge.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "base/input_error.h"
#include "experiments/config/config_tree.h"
#include "experiments/runner/learning_curve.h"
#include "experiments/sweep/completion_record.h"
#include "base/atomic_file.h"
#include "ilpo/data/file_lock.h"

namespace ilpo::sweep {

namespace {

namespace fs = std::filesystem;

/// A merged table: the columns after the sweep's own, and each row by column name.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::pair<const SweepRun*, std::map<std::string, std::string>>> rows;

  void append_file(const SweepRun& run, const fs::path& csv) {
    std::ifstream in(csv);
    if (!in)
      throw InputError(csv.string() + ": missing, although the run's record says it finished");
    std::string line;
    if (!std::getline(in, line)) return;
    const std::vector<std::string> header = runner::split_csv_fields(line);
    for (const auto& name : header)
      if (std::find(columns.begin(), columns.end(), name) == columns.end()) columns.push_back(name);
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const std::vector<std::string> fields = runner::split_csv_fields(line);
      std::map<std::string, std::string> row;
      for (size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
      rows.emplace_back(&run, std::move(row));
    }
  }

  std::string to_csv(const std::vector<std::string>& swept_keys) const {
    // `method` and `env.name` already have the runner's own columns (method, env): not twice.
    std::vector<size_t> written;
    for (size_t k = 0; k < swept_keys.size(); ++k)
      if (swept_keys[k] != "method" && swept_keys[k] != "env.name") written.push_back(k);
    std::ostringstream out;
    out << "run";
    for (const size_t k : written) out << "," << csv_field(swept_keys[k]);
    for (const auto& name : columns) out << "," << name;
    out << "\n";
    for (const auto& [run, row] : rows) {
      out << run->id;
      for (const size_t k : written) out << "," << csv_field(run->swept_values[k]);
      for (const auto& name : columns) {
        const auto it = row.find(name);
        out << "," << (it == row.end() ? "" : it->second);
      }
      out << "\n";
    }
    return out.str();
  }
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("missing");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string damaged_results(const std::string& run_dir) {
  const fs::path curves_path = fs::path(run_dir) / "curves.csv";
  const fs::path summary_path = fs::path(run_dir) / "summary.csv";
  std::vector<runner::CurveRow> rows;
  std::vector<runner::RunSummary> summaries;
  try {
    rows = runner::parse_curves_csv(read_text(curves_path));
  } catch (const std::exception& e) {
    return curves_path.string() + ": " + e.what();
  }
  try {
    summaries = runner::parse_summary_csv(read_text(summary_path));
  } catch (const std::exception& e) {
    return summary_path.string() + ": " + e.what();
  }
  const fs::path config_path = fs::path(run_dir) / "config.yaml";
  int64_t interactions = 0, eval_every = 0;
  try {
    const auto config = config::ConfigTree::load_file(config_path.string());
    interactions = config.get_int("schedule.interactions");
    eval_every = config.get_int("schedule.eval_every");
  } catch (const std::exception& e) {
    return config_path.string() + ": " + e.what();
  }
  const std::string mismatch = runner::results_mismatch(rows, summaries, interactions, eval_every);
  return mismatch.empty() ? "" : summary_path.string() + ": " + mismatch;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

MergeResult merge_results(const Sweep& sweep, const std::string& out_dir, bool verify) {
  const data::FileLock lock = data::FileLock::acquire((fs::path(out_dir) / "merge.lock").string());
  Table curves, summaries;
  MergeResult result;
  for (const auto& run : sweep.runs) {
    const fs::path run_dir = fs::path(out_dir) / "runs" / run.id;
    const auto record = read_completion_record(run_dir.string());
    if (!record || !record->ok()) continue;
    if (const std::string damage = verify ? damaged_results(run_dir.string()) : ""; !damage.empty())
      throw InputError("run " + run.id + " finished, but its results are damaged: " + damage +
                       "; `ilpo sweep` on this directory runs it again");
    curves.append_file(run, run_dir / "curves.csv");
    summaries.append_file(run, run_dir / "summary.csv");
    ++result.runs;
  }
  result.curve_rows = curves.rows.size();
  ilpo::write_file_atomically((fs::path(out_dir) / "curves.csv").string(),
                              curves.to_csv(sweep.swept_keys));
  ilpo::write_file_atomically((fs::path(out_dir) / "summary.csv").string(),
                              summaries.to_csv(sweep.swept_keys));
  return result;
}

}  // namespace ilpo::sweep
