#pragma once
/// Named, string-valued environment parameters (as they arrive from YAML or the command line)
/// and a typed reader that checks them against what the environment declared.

#include <map>
#include <set>
#include <string>

namespace ilpo::envs {

using EnvParams = std::map<std::string, std::string>;

/// Parses "key=value,key=value" (as typed on a command line) into EnvParams.
EnvParams parse_env_params(const std::string& text);

/// Typed access to the parameters of one `make_env` call. Every getter names the environment and
/// the parameter in its error, and records which parameters were read.
class ParamReader {
 public:
  ParamReader(std::string env_name, const EnvParams& values)
      : env_(std::move(env_name)), values_(values) {}

  double get_double(const std::string& key) const;
  int get_int(const std::string& key) const;
  bool get_bool(const std::string& key) const;
  std::string get_string(const std::string& key) const;
  /// Like get_string, but the value must be one of `choices`.
  std::string get_choice(const std::string& key, const std::set<std::string>& choices) const;

 private:
  const std::string& raw(const std::string& key) const;
  std::string env_;
  const EnvParams& values_;
};

}  // namespace ilpo::envs
