#include "experiments/sweep/sweep_spec.h"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>

#include "base/input_error.h"
#include "experiments/config/experiment_config.h"

namespace ilpo::sweep {

namespace {

std::string at(const std::string& source, const YAML::Node& node, const std::string& what) {
  const YAML::Mark mark = node.Mark();
  const std::string place = mark.line < 0 ? source : source + ":" + std::to_string(mark.line + 1);
  return place + ": " + what;
}

/// Keys a grid or case may not set: seeds have their own place, the block cannot nest.
void check_sweepable(const std::string& key, const std::string& where) {
  if (key == "seeds")
    throw InputError(where + ": key 'seeds' cannot be swept here; set sweep.seeds instead");
  if (key == "sweep" || key.rfind("sweep.", 0) == 0)
    throw InputError(where + ": key '" + key + "': a sweep block cannot be swept");
}

std::string sanitize(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-' || c == '+';
    if (!keep) c = '_';
  }
  return out.empty() ? "_" : out;
}

struct ParsedBlock {
  YAML::Node seeds;                                     ///< null: not given
  std::vector<std::pair<Assignment, YAML::Node>> grid;  ///< key (with its place) and its list
  std::vector<std::vector<Assignment>> cases;
};

ParsedBlock parse_block(const YAML::Node& block, const std::string& source) {
  ParsedBlock parsed;
  if (block.IsNull()) return parsed;
  if (!block.IsMap())
    throw InputError(at(source, block, "sweep: expected a map with seeds, grid and/or cases"));
  for (const auto& item : block) {
    const std::string name = item.first.Scalar();
    if (name == "seeds") {
      parsed.seeds = item.second;
    } else if (name == "grid") {
      if (item.second.IsNull()) continue;
      if (!item.second.IsMap())
        throw InputError(at(source, item.first, "sweep.grid: expected a map of key: [values]"));
      for (const auto& entry : item.second) {
        const std::string key = entry.first.Scalar();
        const std::string where = at(source, entry.first, "sweep.grid");
        check_sweepable(key, where);
        if (!entry.second.IsSequence() || entry.second.size() == 0)
          throw InputError(where + ": key '" + key + "': expected a non-empty list of values");
        for (const auto& earlier : parsed.grid)
          if (earlier.first.key == key)
            throw InputError(where + ": key '" + key + "' appears twice");
        parsed.grid.push_back({{key, YAML::Node(), where}, entry.second});
      }
    } else if (name == "cases") {
      if (item.second.IsNull()) continue;
      if (!item.second.IsSequence() || item.second.size() == 0)
        throw InputError(
            at(source, item.first, "sweep.cases: expected a non-empty list of override maps"));
      for (const auto& one_case : item.second) {
        if (!one_case.IsMap())
          throw InputError(
              at(source, one_case, "sweep.cases: each case must be a map of key: value"));
        std::vector<Assignment> assignments;
        for (const auto& entry : one_case) {
          const std::string where = at(source, entry.first, "sweep.cases");
          check_sweepable(entry.first.Scalar(), where);
          assignments.push_back({entry.first.Scalar(), entry.second, where});
        }
        parsed.cases.push_back(assignments);
      }
    } else {
      throw InputError(at(source, item.first,
                          "sweep: unknown key '" + name + "'; expected seeds, grid or cases"));
    }
  }
  for (const auto& one_case : parsed.cases)
    for (const auto& a : one_case)
      for (const auto& g : parsed.grid)
        if (g.first.key == a.key)
          throw InputError(a.where + ": key '" + a.key +
                           "' is also a grid key; set it in the grid or in the cases, not both");
  return parsed;
}

std::vector<uint64_t> resolve_seeds(const YAML::Node& node, const std::string& source) {
  config::ConfigTree scratch;
  scratch.apply_value("seeds", node, at(source, node, "sweep.seeds"));
  std::vector<uint64_t> seeds = scratch.get_seeds("seeds");
  std::set<uint64_t> seen;
  for (const uint64_t s : seeds)
    if (!seen.insert(s).second)
      throw InputError(
          at(source, node, "sweep.seeds: seed " + std::to_string(s) + " appears twice"));
  return seeds;
}

/// Group ids from the groups' resolved env/method and their swept values.
std::vector<std::string> group_ids(
    const std::vector<std::vector<std::string>>& values,
    const std::vector<std::pair<std::string, std::string>>& env_method,
    const std::vector<std::string>& keys) {
  auto build = [&](bool full_keys) {
    std::vector<std::string> ids;
    for (size_t g = 0; g < values.size(); ++g) {
      std::string id = sanitize(env_method[g].first) + "__" + sanitize(env_method[g].second);
      for (size_t k = 0; k < keys.size(); ++k) {
        if (keys[k] == "env.name" || keys[k] == "method" || values[g][k].empty()) continue;
        const std::string label = full_keys ? keys[k] : keys[k].substr(keys[k].rfind('.') + 1);
        id += "__" + sanitize(label + "-" + values[g][k]);
      }
      ids.push_back(id);
    }
    return ids;
  };
  auto unique = [](const std::vector<std::string>& ids) {
    return std::set<std::string>(ids.begin(), ids.end()).size() == ids.size();
  };
  std::vector<std::string> ids = build(false);
  if (unique(ids)) return ids;
  ids = build(true);
  if (unique(ids)) return ids;
  ids = build(false);  // the same settings twice: the short ids, told apart by group index
  std::map<std::string, int> count;
  for (const auto& id : ids) ++count[id];
  for (size_t g = 0; g < ids.size(); ++g)
    if (count[ids[g]] > 1) ids[g] += "__g" + std::to_string(g);
  return ids;
}

}  // namespace

std::string value_text(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  if (!value || value.IsNull()) return "null";
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

Sweep load_sweep(const std::string& path, const std::vector<std::string>& overrides) {
  Sweep sweep;
  sweep.source = path;
  sweep.base = config::ConfigTree::load_file(path, config::SweepBlock::Extract);
  bool seeds_overridden = false;
  for (const auto& assignment : overrides) {
    sweep.base.apply_override(assignment);
    seeds_overridden = seeds_overridden || assignment.rfind("seeds=", 0) == 0;
  }
  if (sweep.base.get_string("name").empty()) {
    YAML::Node stem(std::filesystem::path(path).stem().string());
    sweep.base.apply_value("name", stem, path);
  }
  const ParsedBlock block = parse_block(sweep.base.sweep_block(), path);
  const bool block_has_seeds = block.seeds && !block.seeds.IsNull();
  sweep.seeds = seeds_overridden || !block_has_seeds ? sweep.base.get_seeds("seeds")
                                                     : resolve_seeds(block.seeds, path);
  {
    YAML::Node seeds_node(YAML::NodeType::Sequence);
    for (const uint64_t s : sweep.seeds) seeds_node.push_back(s);
    sweep.base.apply_value("seeds", seeds_node, path);
  }

  // Swept keys: case keys in order of first appearance, then grid keys.
  for (const auto& one_case : block.cases)
    for (const auto& a : one_case)
      if (std::find(sweep.swept_keys.begin(), sweep.swept_keys.end(), a.key) ==
          sweep.swept_keys.end())
        sweep.swept_keys.push_back(a.key);
  for (const auto& g : block.grid) sweep.swept_keys.push_back(g.first.key);

  // Groups: every case crossed with every grid point, first grid key slowest.
  const std::vector<std::vector<Assignment>> cases =
      block.cases.empty() ? std::vector<std::vector<Assignment>>{{}} : block.cases;
  // Counted before anything is expanded (with the product saturating): each run is validated
  // and listed below, so a grid of 10^9 points would otherwise spin for hours.
  size_t points = 1, total = cases.size() * sweep.seeds.size();
  for (const auto& g : block.grid) {
    points *= g.second.size();
    if (__builtin_mul_overflow(total, g.second.size(), &total)) total = SIZE_MAX;
  }
  if (total > kMaxSweepRuns)
    throw InputError(
        path + ": sweep: " + (total == SIZE_MAX ? "more than 2^64" : std::to_string(total)) +
        " runs (" + std::to_string(cases.size()) + " cases x grid x " +
        std::to_string(sweep.seeds.size()) + " seeds), more than the " +
        std::to_string(kMaxSweepRuns) + " one sweep may hold; split it into smaller sweeps");
  std::vector<std::vector<std::string>> values;
  std::vector<std::pair<std::string, std::string>> env_method;
  for (const auto& one_case : cases) {
    for (size_t point = 0; point < points; ++point) {
      SweepGroup group;
      group.assignments = one_case;
      size_t rest = point;
      std::vector<Assignment> grid_part(block.grid.size());
      for (size_t k = block.grid.size(); k-- > 0;) {
        const auto& [key, list] = block.grid[k];
        const YAML::Node& value = list[rest % list.size()];
        grid_part[k] = {key.key, value, at(path, value, "sweep.grid")};
        rest /= list.size();
      }
      group.assignments.insert(group.assignments.end(), grid_part.begin(), grid_part.end());

      // Validate the whole run config now, so a bad key or value stops the sweep before it runs.
      config::ConfigTree tree = sweep.base;
      for (const auto& a : group.assignments) tree.apply_value(a.key, a.value, a.where);
      const config::ExperimentConfig experiment =
          config::to_experiment_config(tree, tree.get_string("name"));
      env_method.emplace_back(experiment.env.name, experiment.method);

      std::vector<std::string> row(sweep.swept_keys.size());
      for (const auto& a : group.assignments) {
        const auto it = std::find(sweep.swept_keys.begin(), sweep.swept_keys.end(), a.key);
        row[static_cast<size_t>(it - sweep.swept_keys.begin())] = value_text(a.value);
      }
      values.push_back(row);
      sweep.groups.push_back(group);
    }
  }
  const auto ids = group_ids(values, env_method, sweep.swept_keys);
  for (size_t g = 0; g < sweep.groups.size(); ++g) {
    sweep.groups[g].id = ids[g];
    for (const uint64_t seed : sweep.seeds) {
      SweepRun run;
      run.index = sweep.runs.size();
      run.group = g;
      run.seed = seed;
      run.id = ids[g] + "__s" + std::to_string(seed);
      run.swept_values = values[g];
      sweep.runs.push_back(run);
    }
  }

  // sweep.yaml: the resolved base config and the block with its seeds written out, so that it is
  // itself a sweep config that expands to exactly these runs.
  YAML::Node root = YAML::Load(sweep.base.to_yaml());
  YAML::Node resolved_block(YAML::NodeType::Map);
  YAML::Node seeds_node(YAML::NodeType::Sequence);
  for (const uint64_t s : sweep.seeds) seeds_node.push_back(s);
  seeds_node.SetStyle(YAML::EmitterStyle::Flow);
  resolved_block["seeds"] = seeds_node;
  const YAML::Node original = sweep.base.sweep_block();
  if (original.IsMap() && original["grid"]) resolved_block["grid"] = original["grid"];
  if (original.IsMap() && original["cases"]) resolved_block["cases"] = original["cases"];
  root["sweep"] = resolved_block;
  YAML::Emitter out;
  out << root;
  sweep.resolved_yaml =
      "# The resolved sweep (base config, --set overrides, sweep block) written by ilpo sweep;\n"
      "# `ilpo sweep status` and `ilpo sweep merge` read it.\n" +
      std::string(out.c_str()) + "\n";
  return sweep;
}

config::ConfigTree run_config_tree(const Sweep& sweep, const SweepRun& run) {
  config::ConfigTree tree = sweep.base;
  for (const auto& a : sweep.groups[run.group].assignments)
    tree.apply_value(a.key, a.value, a.where);
  YAML::Node seeds(YAML::NodeType::Sequence);
  seeds.push_back(run.seed);
  tree.apply_value("seeds", seeds, sweep.source);
  tree.apply_value("name", YAML::Node(run.id), sweep.source);
  return tree;
}

}  // namespace ilpo::sweep
