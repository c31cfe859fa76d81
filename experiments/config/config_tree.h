#pragma once
/// An experiment config as read from YAML: validated against the schema, with `--set`
/// overrides applied and every default filled in. Errors are ilpo::InputError with one line that
/// names the file (and line), the key, and what was expected.
///
/// A top-level `sweep:` block (experiments/sweep/sweep_spec.h, docs/sweeps.md) is not a config
/// key: loading with SweepBlock::Reject (what `ilpo run` does) refuses a config that holds one,
/// so a sweep is never silently run as its base config; SweepBlock::Extract keeps the block aside,
/// unvalidated, for `ilpo sweep`.
///
/// A top-level `base: FILE` (relative to the including file) is not a key either: the file is
/// read first and this one's keys override it; `env.params` entries merge one by one, and the
/// base's `name` is not inherited (a derived file names its own runs). A base may have a base of
/// its own, but not a sweep block.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "experiments/config/config_schema.h"

namespace ilpo::config {

enum class SweepBlock { Reject, Extract };

class ConfigTree {
 public:
  /// Defaults only.
  ConfigTree();
  /// Reads and validates `path`.
  static ConfigTree load_file(const std::string& path, SweepBlock sweep = SweepBlock::Reject);
  /// Validates YAML text; `source` names it in errors.
  static ConfigTree load_string(const std::string& yaml_text, const std::string& source,
                                SweepBlock sweep = SweepBlock::Reject);

  /// Applies "key=value" where value is YAML (`seeds=[1,2]`, `seeds=5`, `ilpo.epochs=3`,
  /// `env.params.max_episode_steps=100`).
  void apply_override(const std::string& assignment);
  /// Sets `key` (a schema key or env.params.NAME) to a YAML value, validated like a file's;
  /// `where` starts every error message (e.g. "sweep.yaml:7: sweep.grid").
  void apply_value(const std::string& key, const YAML::Node& value, const std::string& where);

  int64_t get_int(const std::string& key) const;
  double get_double(const std::string& key) const;
  bool get_bool(const std::string& key) const;
  std::string get_string(const std::string& key) const;
  std::vector<uint64_t> get_seeds(const std::string& key) const;
  std::map<std::string, std::string> get_map(const std::string& key) const;

  /// The resolved config as nested YAML (written next to the results).
  std::string to_yaml() const;
  const std::string& source() const { return source_; }
  /// The `sweep:` block as written (a null node when there is none or it was rejected).
  const YAML::Node& sweep_block() const { return sweep_block_; }

 private:
  /// `includers`: the files whose `base:` chain led here, outermost first (to refuse a cycle).
  static ConfigTree load(const std::string& yaml_text, const std::string& source, SweepBlock sweep,
                         std::vector<std::string> includers);
  static ConfigTree load_base(const YAML::Node& root, const std::string& source,
                              std::vector<std::string> includers);
  void set(const std::string& key, const YAML::Node& value, const std::string& where);
  /// Throws InputError unless `value` fits `k` (whose name in the file is `key`).
  void set_checked(const ConfigKey& k, const std::string& key, const YAML::Node& value,
                   const std::string& where) const;
  void walk(const YAML::Node& node, const std::string& prefix);
  const YAML::Node& value(const std::string& key) const;

  std::string source_;
  std::map<std::string, YAML::Node> values_;
  bool has_base_ = false;  ///< walk merges env.params over the base's instead of replacing it
  YAML::Node sweep_block_;
};

}  // namespace ilpo::config
