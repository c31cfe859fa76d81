#pragma once
/// The table of every experiment config key: its type, default, allowed values and meaning.
/// The validator, `ilpo config describe` and docs/config.md are all generated from this one
/// table, so documentation and checking cannot drift apart. The general keys are written here;
/// each method's section comes from its registration (ilpo/methods/method_registry.h), whose
/// defaults are its option struct's.

#include <optional>
#include <string>
#include <vector>

namespace ilpo::config {

enum class KeyType {
  Int,
  Double,
  Bool,
  String,
  Name,       ///< a run name: one folder name of [A-Za-z0-9._+-], not . or ..; empty allowed
  Choice,     ///< a string from `choices`
  Seeds,      ///< a list of non-negative integers, or a count N meaning 0..N-1
  StringMap,  ///< a map of string values (environment parameters)
};

const char* to_string(KeyType type);

struct ConfigKey {
  std::string path;  ///< dotted, e.g. "ilpo.epochs"
  KeyType type;
  std::string default_yaml;  ///< the default, as YAML text
  std::string doc;           ///< one line
  std::optional<double> min = std::nullopt;
  std::optional<double> max = std::nullopt;
  std::vector<std::string> choices = {};
  /// Non-empty: an older name of that key, accepted in configs and `--set` and stored as it.
  std::string alias_of = {};
};

/// The general keys, then every registered method's section in registration order.
const std::vector<ConfigKey>& config_schema();
/// nullptr when `path` is not a key.
const ConfigKey* find_key(const std::string& path);
/// The key nearest to `path` by edit distance (for "did you mean" hints).
std::string nearest_key(const std::string& path);

/// "allowed" column text: a range, the choices, or empty.
std::string describe_allowed(const ConfigKey& key);

/// Whether `name` can name a run: it becomes one folder below runs/, so it must not climb out of
/// it (`..`, `/`) or need quoting in a shell: [A-Za-z0-9._+-]+, and not `.` or `..`.
bool is_valid_run_name(const std::string& name);
/// The whole table, as aligned plain text or as a Markdown document (docs/config.md).
std::string describe_schema(bool markdown);

}  // namespace ilpo::config
