#include "ilpo/data/metadata_json.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "envs/input_error.h"

namespace ilpo::data {

using nlohmann::json;

std::string ilpo_version() {
#ifdef ILPO_VERSION_STRING
  return ILPO_VERSION_STRING;
#else
  // ilpo::project_version() lives in ilpo_core (it reports LibTorch too), out of reach of this
  // torch-free library; keep this in step with project(ilpo VERSION ...) in CMakeLists.txt.
  return "0.1.0";
#endif
}

namespace {

// ---- writing -------------------------------------------------------------------------------

json bound_value(float v) {
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  return static_cast<double>(v);
}

/// Dumps `j` and turns the string values "Infinity"/"-Infinity" into Python's bare tokens.
std::string dump_python_style(const json& j) {
  std::string text = j.dump();
  for (const std::string token : {"-Infinity", "Infinity"}) {
    const std::string quoted = "\"" + token + "\"";
    for (size_t at = text.find(quoted); at != std::string::npos; at = text.find(quoted, at))
      text.replace(at, quoted.size(), token);
  }
  return text;
}

std::string serialize_observation_space(const envs::ObservationSpace& space) {
  json j = {{"type", "Box"}, {"dtype", envs::to_string(space.dtype)}, {"shape", space.shape}};
  if (space.dtype == envs::ObsDtype::UInt8) {
    j["low"] = 0;
    j["high"] = 255;
  } else {
    json low = json::array(), high = json::array();
    for (float v : space.low) low.push_back(bound_value(v));
    for (float v : space.high) high.push_back(bound_value(v));
    j["low"] = low;
    j["high"] = high;
  }
  return dump_python_style(j);
}

std::string serialize_env_spec(const envs::EnvSpec& spec, const envs::EnvParams& params) {
  json j = {{"id", spec.name},
            {"entry_point", "ilpo:" + spec.name},
            {"reward_threshold", spec.reward_threshold ? json(*spec.reward_threshold) : json()},
            {"nondeterministic", false},
            {"max_episode_steps", spec.max_episode_steps},
            {"order_enforce", true},
            {"disable_env_checker", false},
            {"kwargs", params},
            {"additional_wrappers", json::array()},
            {"vector_entry_point", nullptr}};
  return j.dump();
}

// ---- reading -------------------------------------------------------------------------------

/// Quotes the bare Infinity / -Infinity / NaN tokens that Python's json writes, outside strings.
std::string quote_python_tokens(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      out += c;
      if (c == '\\' && i + 1 < text.size())
        out += text[++i];
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      out += c;
      continue;
    }
    bool replaced = false;
    for (const std::string token : {"-Infinity", "Infinity", "NaN"}) {
      if (text.compare(i, token.size(), token) == 0) {
        out += "\"" + token + "\"";
        i += token.size() - 1;
        replaced = true;
        break;
      }
    }
    if (!replaced) out += c;
  }
  return out;
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(source_ + ": " + what); }

  json parse(const std::string& text, const std::string& what) const {
    try {
      return json::parse(quote_python_tokens(text));
    } catch (const json::parse_error& e) {
      std::string msg = e.what();
      fail(what + " is not valid JSON (" + msg.substr(msg.find(']') + 2) + ")");
    }
  }

  /// An object member that may be a JSON object or a string holding one (Minari's form).
  json document(const json& parent, const std::string& key) const {
    const json& value = require(parent, key, "");
    if (value.is_object()) return value;
    if (value.is_string()) {
      json parsed = parse(value.get<std::string>(), "'" + key + "'");
      if (parsed.is_object()) return parsed;
    }
    fail("'" + key + "' must be a JSON object (or a string holding one)");
  }

  const json& require(const json& object, const std::string& key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end()) fail("missing key '" + where + key + "'");
    return *it;
  }

  int64_t require_count(const json& object, const std::string& key,
                        const std::string& where) const {
    const json& v = require(object, key, where);
    if (!v.is_number_integer() || v.get<int64_t>() < 0)
      fail("'" + where + key + "' must be a non-negative integer, got " + v.dump());
    return v.get<int64_t>();
  }

  double number(const json& v, const std::string& what) const {
    if (v.is_number()) return v.get<double>();
    if (v.is_string()) {
      const std::string s = v.get<std::string>();
      if (s == "Infinity" || s == "inf" || s == "+inf" || s == "+Infinity")
        return std::numeric_limits<double>::infinity();
      if (s == "-Infinity" || s == "-inf") return -std::numeric_limits<double>::infinity();
    }
    fail(what + " must be a number, got " + v.dump());
  }

  void flatten(const json& v, std::vector<float>& out, const std::string& what) const {
    if (v.is_array()) {
      for (const json& item : v) flatten(item, out, what);
    } else {
      out.push_back(static_cast<float>(number(v, what)));
    }
  }

  std::vector<float> bounds(const json& space, const std::string& key, int64_t size) const {
    std::vector<float> values;
    flatten(require(space, key, "observation_space."), values, "observation_space." + key);
    if (values.size() == 1 && size != 1) values.assign(static_cast<size_t>(size), values[0]);
    if (static_cast<int64_t>(values.size()) != size)
      fail("observation_space." + key + " has " + std::to_string(values.size()) +
           " values, expected " + std::to_string(size) + " (the shape's size)");
    return values;
  }

  envs::ObservationSpace observation_space(const json& root) const {
    const json space = document(root, "observation_space");
    const json& type = require(space, "type", "observation_space.");
    if (type != "Box") fail("observation_space.type is " + type.dump() + "; only Box is supported");
    const json& dtype = require(space, "dtype", "observation_space.");
    envs::ObservationSpace result;
    if (dtype == "float32")
      result.dtype = envs::ObsDtype::Float32;
    else if (dtype == "uint8")
      result.dtype = envs::ObsDtype::UInt8;
    else
      fail("observation_space.dtype is " + dtype.dump() + "; supported: float32, uint8");
    const json& shape = require(space, "shape", "observation_space.");
    if (!shape.is_array() || shape.empty())
      fail("observation_space.shape must be a non-empty list, got " + shape.dump());
    for (const json& d : shape) {
      if (!d.is_number_integer() || d.get<int64_t>() <= 0)
        fail("observation_space.shape must hold positive integers, got " + shape.dump());
      result.shape.push_back(d.get<int64_t>());
    }
    if (result.dtype == envs::ObsDtype::UInt8) {
      if (result.shape.size() != 3)
        fail("observation_space: uint8 observations must be images of shape [H, W, C], got " +
             shape.dump());
    } else {
      result.low = bounds(space, "low", result.size());
      result.high = bounds(space, "high", result.size());
    }
    return result;
  }

  int num_actions(const json& root) const {
    const json space = document(root, "action_space");
    const json& type = require(space, "type", "action_space.");
    if (type != "Discrete")
      fail("action_space.type is " + type.dump() + "; only Discrete is supported");
    const json& n = require(space, "n", "action_space.");
    if (!n.is_number_integer() || n.get<int64_t>() < 1 || n.get<int64_t>() > (1 << 30))
      fail("action_space.n must be a positive integer, got " + n.dump());
    const auto start = space.find("start");
    if (start != space.end() && *start != 0)
      fail("action_space.start is " + start->dump() +
           "; only Discrete spaces starting at 0 are supported");
    const auto dtype = space.find("dtype");
    if (dtype != space.end() &&
        !(dtype->is_string() && (dtype->get<std::string>().rfind("int", 0) == 0 ||
                                 dtype->get<std::string>().rfind("uint", 0) == 0)))
      fail("action_space.dtype is " + dtype->dump() + ", expected an integer type");
    return static_cast<int>(n.get<int64_t>());
  }

  static std::string param_text(const json& v) {
    if (v.is_string()) return v.get<std::string>();
    return v.dump();  // numbers and booleans as JSON writes them: 0.5, 3, true
  }

  envs::EnvParams params(const json& object, const std::string& what) const {
    if (object.is_null()) return {};
    if (!object.is_object()) fail(what + " must be an object, got " + object.dump());
    envs::EnvParams result;
    for (const auto& [key, value] : object.items()) result[key] = param_text(value);
    return result;
  }

  void env_spec(const json& root, DatasetMetadata& m) const {
    const json spec = document(root, "env_spec");
    const json& id = require(spec, "id", "env_spec.");
    if (!id.is_string() || id.get<std::string>().empty())
      fail("env_spec.id must be a non-empty string");
    m.env_spec.name = id.get<std::string>();
    const auto steps = spec.find("max_episode_steps");
    if (steps != spec.end() && !steps->is_null()) {
      if (!steps->is_number_integer() || steps->get<int64_t>() < 0 ||
          steps->get<int64_t>() > INT32_MAX)
        fail("env_spec.max_episode_steps must be a non-negative integer or null, got " +
             steps->dump());
      m.env_spec.max_episode_steps = static_cast<int>(steps->get<int64_t>());
    }
    const auto threshold = spec.find("reward_threshold");
    if (threshold != spec.end() && !threshold->is_null())
      m.env_spec.reward_threshold = number(*threshold, "env_spec.reward_threshold");
    const auto kwargs = spec.find("kwargs");
    if (kwargs != spec.end()) m.provenance.env_params = params(*kwargs, "env_spec.kwargs");
  }

  void provenance(const json& root, DatasetMetadata& m) const {
    m.provenance.env_name = m.env_spec.name;
    const auto it = root.find("provenance");
    if (it == root.end() || it->is_null()) return;
    if (!it->is_object()) fail("'provenance' must be an object");
    const json& p = *it;
    DatasetProvenance& out = m.provenance;
    auto text = [&](const char* key, std::string& field) {
      const auto v = p.find(key);
      if (v == p.end() || v->is_null()) return;
      if (!v->is_string()) fail(std::string("provenance.") + key + " must be a string");
      field = v->get<std::string>();
    };
    text("env_name", out.env_name);
    text("expert", out.expert);
    text("ilpo_version", out.ilpo_version);
    text("created", out.created);
    if (const auto v = p.find("env_params"); v != p.end())
      out.env_params = params(*v, "provenance.env_params");
    if (const auto v = p.find("noise"); v != p.end() && !v->is_null()) {
      out.noise = number(*v, "provenance.noise");
      if (!(out.noise >= 0.0 && out.noise <= 1.0)) fail("provenance.noise must lie in [0, 1]");
    }
    if (const auto v = p.find("seed"); v != p.end() && !v->is_null()) {
      if (!v->is_number_unsigned())
        fail("provenance.seed must be a non-negative integer, got " + v->dump());
      out.seed = v->get<uint64_t>();
    }
    if (const auto v = p.find("expert_clean_return"); v != p.end() && !v->is_null())
      out.expert_clean_return = number(*v, "provenance.expert_clean_return");
  }

 private:
  std::string source_;
};

}  // namespace

std::string metadata_to_json(const DatasetMetadata& m) {
  const DatasetProvenance& p = m.provenance;
  json provenance = {
      {"env_name", p.env_name},
      {"env_params", p.env_params},
      {"expert", p.expert},
      {"noise", p.noise},
      {"seed", p.seed},
      {"expert_clean_return", p.expert_clean_return ? json(*p.expert_clean_return) : json()},
      {"ilpo_version", p.ilpo_version},
      {"created", p.created}};
  json root = {
      {"dataset_id", p.dataset_id},
      {"total_episodes", m.total_episodes},
      {"total_steps", m.total_steps},
      {"data_format", "hdf5"},
      {"observation_space", serialize_observation_space(m.env_spec.observation_space)},
      {"action_space",
       json({{"type", "Discrete"}, {"dtype", "int64"}, {"start", 0}, {"n", m.env_spec.num_actions}})
           .dump()},
      {"env_spec", serialize_env_spec(m.env_spec, p.env_params)},
      {"provenance", provenance}};
  return root.dump(2) + "\n";
}

DatasetMetadata metadata_from_json(const std::string& text, const std::string& source) {
  const Reader reader(source);
  const json root = reader.parse(text, "the file");
  if (!root.is_object()) reader.fail("expected a JSON object at the top level");
  DatasetMetadata m;
  m.total_episodes = reader.require_count(root, "total_episodes", "");
  m.total_steps = reader.require_count(root, "total_steps", "");
  if (const auto id = root.find("dataset_id"); id != root.end() && !id->is_null()) {
    if (!id->is_string()) reader.fail("'dataset_id' must be a string");
    m.provenance.dataset_id = id->get<std::string>();
  }
  if (const auto format = root.find("data_format"); format != root.end() && *format != "hdf5")
    reader.fail("data_format is " + format->dump() + "; only hdf5 is supported");
  m.env_spec.observation_space = reader.observation_space(root);
  m.env_spec.num_actions = reader.num_actions(root);
  reader.env_spec(root, m);
  reader.provenance(root, m);
  return m;
}

void write_metadata_file(const std::string& path, const DatasetMetadata& metadata) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << metadata_to_json(metadata);
  out.close();
  if (!out) throw InputError(path + ": cannot write (disk full or permission denied?)");
}

DatasetMetadata read_metadata_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": missing or unreadable");
  std::ostringstream text;
  text << in.rdbuf();
  return metadata_from_json(text.str(), path);
}

}  // namespace ilpo::data
