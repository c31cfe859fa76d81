#include "experiments/runner/learning_curve.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace ilpo::runner {

namespace {
std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}
double score(double r, double expert, double random) {
  const double span = expert - random;
  if (std::isnan(expert) || std::fabs(span) < 1e-12)
    return std::numeric_limits<double>::quiet_NaN();
  return (r - random) / span;
}
}  // namespace

std::string to_csv(const std::vector<CurveRow>& rows) {
  std::vector<std::string> metric_names;
  for (const auto& row : rows)
    for (const auto& m : row.metrics)
      if (std::find(metric_names.begin(), metric_names.end(), m.name) == metric_names.end())
        metric_names.push_back(m.name);
  std::ostringstream out;
  out << "env,method,seed,interactions,return_mean,return_std,episodes,wall_seconds";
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
  out << "env,method,seed,final_return,best_return,interactions_to_expert,expert_return,random_"
         "return,final_score\n";
  for (const auto& s : summaries)
    out << s.env << "," << s.method << "," << s.seed << "," << number(s.final_return) << ","
        << number(s.best_return) << "," << s.interactions_to_expert << ","
        << number(s.expert_return) << "," << number(s.random_return) << "," << number(s.final_score)
        << "\n";
  return out.str();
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

}  // namespace ilpo::runner
