#include "experiments/runner/learning_curve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace ilpo::runner {

namespace {
std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

std::vector<std::vector<std::string>> csv_lines(const std::string& text, const std::string& header,
                                                size_t fixed_columns, size_t* columns) {
  // Every line is written whole with its newline: a missing last newline means a cut file,
  // whose last field may still parse (a number cut to fewer digits).
  if (!text.empty() && text.back() != '\n')
    throw std::runtime_error("the last line is cut off (no newline at the end)");
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind(header, 0) != 0)
    throw std::runtime_error("line 1 is not the header \"" + header + "...\"");
  *columns = split_csv_fields(line).size();
  std::vector<std::vector<std::string>> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    auto fields = split_csv_fields(line);
    if (fields.size() != *columns || fields.size() < fixed_columns)
      throw std::runtime_error("line " + std::to_string(number) + " has " +
                               std::to_string(fields.size()) + " fields, expected " +
                               std::to_string(*columns));
    rows.push_back(std::move(fields));
  }
  return rows;
}

double parse_double(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw std::runtime_error("'" + s + "' is not a number");
  return v;
}

int64_t parse_int(const std::string& s) {
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0') throw std::runtime_error("'" + s + "' is not an integer");
  return v;
}

uint64_t parse_uint(const std::string& s) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || s[0] == '-' || *end != '\0')
    throw std::runtime_error("'" + s + "' is not a seed");
  return v;
}

constexpr const char* kCurveHeader =
    "env,method,seed,interactions,return_mean,return_std,episodes,wall_seconds";
constexpr const char* kSummaryHeader =
    "env,method,seed,final_return,best_return,interactions_to_expert,expert_return,random_"
    "return,final_score";

double score(double r, double expert, double random) {
  const double span = expert - random;
  if (std::isnan(expert) || std::fabs(span) < 1e-12)
    return std::numeric_limits<double>::quiet_NaN();
  return (r - random) / span;
}
}  // namespace

std::vector<std::string> split_csv_fields(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

std::string to_csv(const std::vector<CurveRow>& rows) {
  std::vector<std::string> metric_names;
  for (const auto& row : rows)
    for (const auto& m : row.metrics)
      if (std::find(metric_names.begin(), metric_names.end(), m.name) == metric_names.end())
        metric_names.push_back(m.name);
  std::ostringstream out;
  out << kCurveHeader;
  for (const auto& name : metric_names) out << "," << name;
  out << "\n";
  for (const auto& row : rows) {
    out << row.env << "," << row.method << "," << row.seed << "," << row.interactions << ","
        << number(row.return_mean) << "," << number(row.return_std) << "," << row.episodes << ","
        << number(row.wall_seconds);
    for (const auto& name : metric_names) {
      out << ",";
      for (const auto& m : row.metrics)
        if (m.name == name) out << number(m.value);
    }
    out << "\n";
  }
  return out.str();
}

std::vector<CurveRow> parse_curves_csv(const std::string& text) {
  size_t columns = 0;
  const auto lines = csv_lines(text, kCurveHeader, 8, &columns);
  std::istringstream header_in(text);
  std::string header;
  std::getline(header_in, header);
  const auto names = split_csv_fields(header);
  std::vector<CurveRow> rows;
  for (const auto& f : lines) {
    CurveRow row;
    row.env = f[0];
    row.method = f[1];
    row.seed = parse_uint(f[2]);
    row.interactions = parse_int(f[3]);
    row.return_mean = parse_double(f[4]);
    row.return_std = parse_double(f[5]);
    row.episodes = static_cast<int>(parse_int(f[6]));
    row.wall_seconds = parse_double(f[7]);
    for (size_t c = 8; c < columns; ++c)
      if (!f[c].empty()) row.metrics.push_back({names[c], parse_double(f[c])});
    rows.push_back(std::move(row));
  }
  return rows;
}

RunSummary summarize(const std::vector<CurveRow>& rows, double expert_return,
                     double random_return) {
  RunSummary s;
  s.expert_return = expert_return;
  s.random_return = random_return;
  if (rows.empty()) return s;
  s.env = rows.front().env;
  s.method = rows.front().method;
  s.seed = rows.front().seed;
  s.final_return = rows.back().return_mean;
  s.best_return = rows.front().return_mean;
  for (const auto& row : rows) {
    s.best_return = std::max(s.best_return, row.return_mean);
    if (s.interactions_to_expert < 0 && row.return_mean >= expert_return)
      s.interactions_to_expert = row.interactions;
  }
  s.final_score = score(s.final_return, expert_return, random_return);
  return s;
}

std::string to_csv(const std::vector<RunSummary>& summaries) {
  std::ostringstream out;
  out << kSummaryHeader << "\n";
  for (const auto& s : summaries)
    out << s.env << "," << s.method << "," << s.seed << "," << number(s.final_return) << ","
        << number(s.best_return) << "," << s.interactions_to_expert << ","
        << number(s.expert_return) << "," << number(s.random_return) << "," << number(s.final_score)
        << "\n";
  return out.str();
}

std::vector<RunSummary> parse_summary_csv(const std::string& text) {
  size_t columns = 0;
  std::vector<RunSummary> summaries;
  for (const auto& f : csv_lines(text, kSummaryHeader, 9, &columns)) {
    RunSummary s;
    s.env = f[0];
    s.method = f[1];
    s.seed = parse_uint(f[2]);
    s.final_return = parse_double(f[3]);
    s.best_return = parse_double(f[4]);
    s.interactions_to_expert = parse_int(f[5]);
    s.expert_return = parse_double(f[6]);
    s.random_return = parse_double(f[7]);
    s.final_score = parse_double(f[8]);
    summaries.push_back(std::move(s));
  }
  return summaries;
}

std::string describe(const RunSummary& s) {
  std::ostringstream out;
  out << s.env << " " << s.method << " seed " << s.seed << ": final return "
      << number(s.final_return);
  if (std::isnan(s.expert_return)) {
    out << ", best " << number(s.best_return) << " (no expert return to compare with)";
    return out.str();
  }
  out << " (score " << number(std::round(s.final_score * 1000) / 1000) << "), best "
      << number(s.best_return) << ", expert's return " << number(s.expert_return);
  if (s.interactions_to_expert >= 0)
    out << " reached after " << s.interactions_to_expert << " interactions";
  else
    out << " never reached";
  return out.str();
}

std::string results_mismatch(const std::vector<CurveRow>& rows,
                             const std::vector<RunSummary>& summaries, int64_t interactions,
                             int64_t eval_every) {
  // The two x-axes a run writes: with the final point at the budget, or without it.
  std::vector<int64_t> offline_axis, online_axis;
  for (int64_t t = 0; t <= interactions && eval_every > 0; t += eval_every)
    offline_axis.push_back(t);
  for (int64_t t = 0; t < interactions && eval_every > 0; t += eval_every) online_axis.push_back(t);
  online_axis.push_back(interactions);
  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  std::map<uint64_t, std::vector<CurveRow>> by_seed;
  for (const auto& row : rows) by_seed[row.seed].push_back(row);
  std::map<uint64_t, const RunSummary*> summary_of;
  for (const auto& s : summaries) {
    if (!summary_of.emplace(s.seed, &s).second)
      return "seed " + std::to_string(s.seed) + " has two summary rows";
    if (!by_seed.count(s.seed))
      return "seed " + std::to_string(s.seed) + " has a summary row but no curve rows";
  }
  for (const auto& [seed, seed_rows] : by_seed) {
    const auto it = summary_of.find(seed);
    if (it == summary_of.end())
      return "seed " + std::to_string(seed) + " has curve rows but no summary row";
    const RunSummary& s = *it->second;
    const RunSummary expected = summarize(seed_rows, s.expert_return, s.random_return);
    if (!same(expected.final_return, s.final_return) ||
        !same(expected.best_return, s.best_return) ||
        expected.interactions_to_expert != s.interactions_to_expert)
      return "seed " + std::to_string(seed) + ": its summary row does not match its curve rows";
    std::vector<int64_t> axis;
    for (const auto& row : seed_rows) axis.push_back(row.interactions);
    if (axis != online_axis && axis != offline_axis)
      return "seed " + std::to_string(seed) + " has " + std::to_string(axis.size()) +
             " curve rows ending at " + std::to_string(axis.back()) +
             " interactions, not an evaluation every " + std::to_string(eval_every) + " up to " +
             std::to_string(interactions);
  }
  return "";
}

}  // namespace ilpo::runner
