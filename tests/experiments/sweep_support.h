#pragma once
// Helpers for the `ilpo sweep` tests: config files, CSV reading, run records.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::vector<std::string> text_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

/// The CSV's lines with the wall_seconds column removed (the one thing that differs between
/// two otherwise identical sweeps).
inline std::vector<std::string> csv_without_wall_seconds(const std::filesystem::path& path) {
  const auto lines = text_lines(read_text(path));
  if (lines.empty()) return lines;
  const auto header = split_csv_line(lines[0]);
  const auto column = std::find(header.begin(), header.end(), "wall_seconds") - header.begin();
  std::vector<std::string> out;
  for (const auto& line : lines) {
    auto fields = split_csv_line(line);
    if (column < static_cast<long>(fields.size())) fields.erase(fields.begin() + column);
    std::string joined;
    for (size_t i = 0; i < fields.size(); ++i) joined += (i ? "," : "") + fields[i];
    out.push_back(joined);
  }
  return out;
}

/// A fast sweep: random and expert need no training. 2 cases x 2 methods x `seeds` seeds.
inline std::string tiny_sweep_yaml(int seeds = 2) {
  return "name: tiny\n"
         "method: random\n"
         "schedule: {interactions: 100, eval_every: 50, eval_episodes: 2}\n"
         "sweep:\n"
         "  seeds: " +
         std::to_string(seeds) +
         "\n"
         "  grid:\n"
         "    method: [random, expert]\n"
         "  cases:\n"
         "    - {env.name: CartPole-v1}\n"
         "    - {env.name: Acrobot-v1, env.params.max_episode_steps: 50}\n";
}

inline size_t count_lines_with(const std::string& text, const std::string& needle) {
  size_t n = 0;
  for (const auto& line : text_lines(text)) n += line.find(needle) != std::string::npos;
  return n;
}
