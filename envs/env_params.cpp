#include "envs/env_params.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

#include "base/input_error.h"

namespace ilpo::envs {

EnvParams parse_env_params(const std::string& text) {
  EnvParams params;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("env parameter '" + item + "': expected key=value");
    params[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return params;
}

const std::string& ParamReader::raw(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end())
    throw InputError(env_ + ": parameter '" + key + "' has no value (registry bug: undeclared)");
  return it->second;
}

double ParamReader::get_double(const std::string& key) const {
  const std::string& text = raw(key);
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE)
    throw InputError(env_ + ": parameter '" + key + "' = '" + text + "': expected a number");
  return value;
}

int ParamReader::get_int(const std::string& key) const {
  const std::string& text = raw(key);
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || value < -2147483647L ||
      value > 2147483647L)
    throw InputError(env_ + ": parameter '" + key + "' = '" + text + "': expected an integer");
  return static_cast<int>(value);
}

bool ParamReader::get_bool(const std::string& key) const {
  const std::string& text = raw(key);
  if (text == "true" || text == "1" || text == "on" || text == "yes") return true;
  if (text == "false" || text == "0" || text == "off" || text == "no") return false;
  throw InputError(env_ + ": parameter '" + key + "' = '" + text + "': expected true or false");
}

std::string ParamReader::get_string(const std::string& key) const {
  return raw(key);
}

std::string ParamReader::get_choice(const std::string& key,
                                    const std::set<std::string>& choices) const {
  const std::string& text = raw(key);
  if (choices.count(text)) return text;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  throw InputError(env_ + ": parameter '" + key + "' = '" + text + "': expected one of " + list);
}

}  // namespace ilpo::envs
