#include "envs/golden_replay.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "base/input_error.h"

namespace ilpo::envs {

namespace {

std::vector<std::string> split_csv_line(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();  // files written on Windows
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

/// Column indices of a family such as state0, state1, ...
std::vector<int> family(const std::vector<std::string>& header, const std::string& prefix) {
  std::vector<int> columns;
  for (int k = 0;; ++k) {
    const std::string name = prefix + std::to_string(k);
    int found = -1;
    for (size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) found = static_cast<int>(c);
    if (found < 0) return columns;
    columns.push_back(found);
  }
}

int column(const std::vector<std::string>& header, const std::string& name,
           const std::string& path) {
  for (size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return static_cast<int>(c);
  throw InputError(path + ": header has no column '" + name + "'");
}

double scaled_error(double ours, double reference) {
  const double diff = std::fabs(ours - reference);
  if (std::isnan(ours) != std::isnan(reference)) return INFINITY;
  return std::fabs(reference) > 1.0 ? diff / std::fabs(reference) : diff;
}

}  // namespace

ReplayReport replay_reference_csv(Env& env, const std::string& csv_path,
                                  const ReplayTolerance& tolerance) {
  std::ifstream in(csv_path);
  if (!in) throw InputError(csv_path + ": cannot open reference trajectory");
  std::string line;
  if (!std::getline(in, line)) throw InputError(csv_path + ": empty file, expected a CSV header");
  const auto header = split_csv_line(line);
  const int c_episode = column(header, "episode", csv_path);
  const int c_step = column(header, "step", csv_path);
  const int c_action = column(header, "action", csv_path);
  const int c_reward = column(header, "reward", csv_path);
  const int c_terminated = column(header, "terminated", csv_path);
  const int c_truncated = column(header, "truncated", csv_path);
  const auto c_state = family(header, "state");
  const auto c_next_state = family(header, "next_state");
  const auto c_next_obs = family(header, "next_obs");
  if (!env.has_state_vector())
    throw InputError(env.spec().name + " cannot be replayed: no state vector");
  const size_t dims = env.state_vector().size();
  if (c_state.size() != dims || c_next_state.size() != dims)
    throw InputError(csv_path + ": has " + std::to_string(c_state.size()) + " state columns, " +
                     env.spec().name + " has " + std::to_string(dims));
  if (static_cast<int64_t>(c_next_obs.size()) != env.spec().observation_space.size())
    throw InputError(csv_path + ": has " + std::to_string(c_next_obs.size()) +
                     " next_obs columns, " + env.spec().name + " observes " +
                     std::to_string(env.spec().observation_space.size()));

  ReplayReport report;
  StepResult result;
  std::vector<double> state(dims);
  int64_t line_number = 1;
  auto note = [&](const std::string& what) {
    if (report.first_mismatch.empty())
      report.first_mismatch = "line " + std::to_string(line_number) + ": " + what;
  };
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const auto fields = split_csv_line(line);
    if (fields.size() != header.size())
      throw InputError(csv_path + ":" + std::to_string(line_number) + ": expected " +
                       std::to_string(header.size()) + " fields, got " +
                       std::to_string(fields.size()));
    auto number = [&](int c) {
      try {
        size_t used = 0;
        const double v = std::stod(fields[c], &used);
        if (used != fields[c].size()) throw std::invalid_argument("trailing");
        return v;
      } catch (const std::exception&) {
        throw InputError(csv_path + ":" + std::to_string(line_number) + ": column '" + header[c] +
                         "' = '" + fields[c] + "' is not a number");
      }
    };
    for (size_t k = 0; k < dims; ++k) state[k] = number(c_state[k]);
    const int step = static_cast<int>(number(c_step));
    (void)c_episode;
    env.set_state_vector(state, step);
    env.step(static_cast<int>(number(c_action)), result);
    ++report.rows;

    const auto next = env.state_vector();
    bool state_bad = false, obs_bad = false;
    for (size_t k = 0; k < dims; ++k) {
      const double e = scaled_error(next[k], number(c_next_state[k]));
      report.max_state_error = std::max(report.max_state_error, e);
      if (!(e <= tolerance.state)) {
        state_bad = true;
        note("next_state" + std::to_string(k) + " ours " + std::to_string(next[k]) + " reference " +
             fields[c_next_state[k]]);
      }
    }
    for (size_t k = 0; k < c_next_obs.size(); ++k) {
      const double e = scaled_error(result.observation.values[k], number(c_next_obs[k]));
      report.max_observation_error = std::max(report.max_observation_error, e);
      if (!(e <= tolerance.observation)) {
        obs_bad = true;
        note("next_obs" + std::to_string(k) + " ours " +
             std::to_string(result.observation.values[k]) + " reference " + fields[c_next_obs[k]]);
      }
    }
    report.state_mismatches += state_bad;
    report.observation_mismatches += obs_bad;
    if (result.reward != number(c_reward)) {
      ++report.reward_mismatches;
      note("reward ours " + std::to_string(result.reward) + " reference " + fields[c_reward]);
    }
    report.terminations += number(c_terminated) != 0;
    report.truncations += number(c_truncated) != 0;
    if (result.terminated != (number(c_terminated) != 0) ||
        result.truncated != (number(c_truncated) != 0)) {
      ++report.flag_mismatches;
      note("terminated/truncated ours " + std::to_string(result.terminated) + "/" +
           std::to_string(result.truncated) + " reference " + fields[c_terminated] + "/" +
           fields[c_truncated]);
    }
  }
  if (report.rows == 0) throw InputError(csv_path + ": no rows after the header");
  return report;
}

}  // namespace ilpo::envs
