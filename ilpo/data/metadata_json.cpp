#include "ilpo/data/metadata_json.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "base/input_error.h"
#include "envs/registry.h"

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

using ordered = nlohmann::ordered_json;

/// The text Python's json.dumps gives (separators ", " and ": ", keys in the given order, bare
/// Infinity / -Infinity): what Gymnasium's EnvSpec.to_json and Minari's serialize_space write.
void dump_python(const ordered& j, std::string& out) {
  if (j.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      if (!first) out += ", ";
      first = false;
      out += ordered(key).dump();
      out += ": ";
      dump_python(value, out);
    }
    out += '}';
  } else if (j.is_array()) {
    out += '[';
    for (size_t i = 0; i < j.size(); ++i) {
      if (i) out += ", ";
      dump_python(j[i], out);
    }
    out += ']';
  } else if (j.is_number_float() && std::isinf(j.get<double>())) {
    out += j.get<double>() > 0 ? "Infinity" : "-Infinity";
  } else {
    out += j.dump();  // numbers as the shortest round-trip text (475.0), strings escaped
  }
}

std::string python_dumps(const ordered& j) {
  std::string out;
  dump_python(j, out);
  return out;
}

/// `values` (row-major, the space's size) as nested lists of the space's shape, as numpy's
/// tolist() gives them: Minari builds the bounds with np.array(list, dtype), and Gymnasium's Box
/// wants arrays of the space's shape.
ordered nested(const std::vector<int64_t>& shape, size_t dim,
               const std::function<ordered()>& next) {
  ordered list = ordered::array();
  for (int64_t i = 0; i < shape[dim]; ++i)
    list.push_back(dim + 1 == shape.size() ? next() : nested(shape, dim + 1, next));
  return list;
}

std::string serialize_observation_space(const envs::ObservationSpace& space) {
  ordered j = {{"type", "Box"}, {"dtype", envs::to_string(space.dtype)}, {"shape", space.shape}};
  if (space.dtype == envs::ObsDtype::UInt8) {
    j["low"] = nested(space.shape, 0, [] { return ordered(0); });
    j["high"] = nested(space.shape, 0, [] { return ordered(255); });
  } else {
    for (const auto& [key, values] : {std::pair{"low", &space.low}, {"high", &space.high}}) {
      size_t at = 0;
      j[key] = nested(space.shape, 0,
                      [&, v = values] { return ordered(static_cast<double>((*v).at(at++))); });
    }
  }
  return python_dumps(j);
}

/// A parameter's text as a typed JSON value: true/false (and on/off, yes/no), integers, numbers,
/// else the string itself.
ordered typed_value(const std::string& text) {
  if (text == "true" || text == "on" || text == "yes") return true;
  if (text == "false" || text == "off" || text == "no") return false;
  if (!text.empty()) {
    char* end = nullptr;
    errno = 0;
    const long long integer = std::strtoll(text.c_str(), &end, 10);
    if (*end == '\0' && errno == 0) return integer;
    errno = 0;
    const double number = std::strtod(text.c_str(), &end);
    if (*end == '\0' && errno == 0 && std::isfinite(number)) return number;
  }
  return text;
}

/// How Gymnasium registers the environments whose dynamics ilpo reproduces (to 1e-9, see
/// tests/data/golden_README.md), so that Minari's recover_environment() builds Gymnasium's own.
struct GymnasiumEnv {
  const char* name;
  const char* entry_point;
  const char* vector_entry_point;        ///< nullptr: none registered
  std::vector<const char*> bool_kwargs;  ///< ilpo parameters the constructor takes, as booleans
  /// ilpo parameters Gymnasium fixes as class attributes: only their default can be expressed.
  std::vector<std::pair<const char*, const char*>> fixed;
};

const std::vector<GymnasiumEnv>& gymnasium_envs() {
  static const std::vector<GymnasiumEnv> envs = {
      {"CartPole-v0",
       "gymnasium.envs.classic_control.cartpole:CartPoleEnv",
       "gymnasium.envs.classic_control.cartpole:CartPoleVectorEnv",
       {"sutton_barto_reward"},
       {}},
      {"CartPole-v1",
       "gymnasium.envs.classic_control.cartpole:CartPoleEnv",
       "gymnasium.envs.classic_control.cartpole:CartPoleVectorEnv",
       {"sutton_barto_reward"},
       {}},
      {"Acrobot-v1",
       "gymnasium.envs.classic_control.acrobot:AcrobotEnv",
       nullptr,
       {},
       {{"dynamics", "book"}, {"torque_noise_max", "0"}}},
      {"MountainCar-v0",
       "gymnasium.envs.classic_control.mountain_car:MountainCarEnv",
       nullptr,
       {},
       {}},
  };
  return envs;
}

bool parse_bool(const std::string& text, bool& value) {
  if (text == "true" || text == "1" || text == "on" || text == "yes") return value = true, true;
  if (text == "false" || text == "0" || text == "off" || text == "no") return value = false, true;
  return false;
}

/// Gymnasium's entry point and typed kwargs for `spec` built with `params`, when Gymnasium's own
/// environment is the same one; nullptr otherwise.
const GymnasiumEnv* gymnasium_equivalent(const envs::EnvSpec& spec, const envs::EnvParams& params,
                                         ordered& kwargs) {
  const GymnasiumEnv* found = nullptr;
  for (const GymnasiumEnv& g : gymnasium_envs())
    if (spec.name == g.name) found = &g;
  if (!found) return nullptr;
  kwargs = ordered::object();
  for (const auto& [key, text] : params) {
    if (key == envs::EnvRegistry::kMaxEpisodeStepsParam) continue;
    bool flag = false;
    if (std::find(found->bool_kwargs.begin(), found->bool_kwargs.end(), key) !=
            found->bool_kwargs.end() &&
        parse_bool(text, flag)) {
      kwargs[key] = flag;
      continue;
    }
    const auto fixed = std::find_if(found->fixed.begin(), found->fixed.end(),
                                    [&](const auto& f) { return key == f.first; });
    if (fixed != found->fixed.end() && typed_value(text) == typed_value(fixed->second)) continue;
    return nullptr;  // a setting Gymnasium's constructor cannot express
  }
  return found;
}

std::string serialize_env_spec(const envs::EnvSpec& spec, const envs::EnvParams& params) {
  ordered kwargs;
  const GymnasiumEnv* gym = gymnasium_equivalent(spec, params, kwargs);
  if (!gym) {
    kwargs = ordered::object();
    for (const auto& [key, text] : params)
      if (key != envs::EnvRegistry::kMaxEpisodeStepsParam) kwargs[key] = typed_value(text);
  }
  // The fields of Gymnasium's EnvSpec, in its order (EnvSpec.to_json).
  const ordered j = {
      {"id", spec.name},
      {"entry_point", gym ? std::string(gym->entry_point) : kIlpoEntryPointPrefix + spec.name},
      {"reward_threshold", spec.reward_threshold ? ordered(*spec.reward_threshold) : ordered()},
      {"nondeterministic", false},
      {"max_episode_steps", spec.max_episode_steps},
      {"order_enforce", true},
      {"disable_env_checker", false},
      {"kwargs", kwargs},
      {"additional_wrappers", ordered::array()},
      {"vector_entry_point",
       gym && gym->vector_entry_point ? ordered(gym->vector_entry_point) : ordered()}};
  return python_dumps(j);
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
      const double d = number(v, what);  // float64 bounds beyond float32's range become inf
      const double limit = std::numeric_limits<float>::max();
      out.push_back(d > limit    ? std::numeric_limits<float>::infinity()
                    : d < -limit ? -std::numeric_limits<float>::infinity()
                                 : static_cast<float>(d));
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

  envs::ObservationSpace observation_space(const json& root, std::string& stored_dtype) const {
    const json space = document(root, "observation_space");
    const json& type = require(space, "type", "observation_space.");
    if (type != "Box") fail("observation_space.type is " + type.dump() + "; only Box is supported");
    const json& dtype = require(space, "dtype", "observation_space.");
    envs::ObservationSpace result;
    if (dtype == "float32" || dtype == "float64" || dtype == "float16")
      result.dtype = envs::ObsDtype::Float32;  // float64 and float16 are converted on reading
    else if (dtype == "uint8")
      result.dtype = envs::ObsDtype::UInt8;
    else
      fail("observation_space.dtype is " + dtype.dump() +
           "; supported: float32, float64, float16 (read as float32), uint8 (images)");
    stored_dtype = dtype.get<std::string>();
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
    // Minari writes no env_spec for a dataset made from buffers without an environment: the
    // name stays empty and the runner decides (run_demonstrations.cpp).
    if (const auto it = root.find("env_spec"); it == root.end() || it->is_null()) return;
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
    if (const auto v = p.find("random_return"); v != p.end() && !v->is_null())
      out.random_return = number(*v, "provenance.random_return");
    out.clean_episodes = episode_count(p, "clean_episodes");
    out.random_episodes = episode_count(p, "random_episodes");
  }

  int episode_count(const json& p, const char* key) const {
    const auto v = p.find(key);
    if (v == p.end() || v->is_null()) return 0;
    if (!v->is_number_unsigned() || v->get<uint64_t>() > INT32_MAX)
      fail(std::string("provenance.") + key + " must be a non-negative integer, got " + v->dump());
    return static_cast<int>(v->get<uint64_t>());
  }

  /// Minari's descriptive keys and reference scores (all optional). A dataset without ilpo's
  /// provenance takes its demonstrator's return from ref_max_score, as Minari defines it.
  void minari_fields(const json& root, DatasetMetadata& m) const {
    DatasetProvenance& out = m.provenance;
    auto text = [&](const char* key, std::string& field) {
      const auto v = root.find(key);
      if (v == root.end() || v->is_null()) return;
      if (!v->is_string()) fail(std::string("'") + key + "' must be a string, got " + v->dump());
      field = v->get<std::string>();
    };
    text("algorithm_name", out.algorithm_name);
    text("code_permalink", out.code_permalink);
    text("description", out.description);
    if (const auto v = root.find("author"); v != root.end() && !v->is_null()) {
      if (v->is_string()) {
        out.authors = {v->get<std::string>()};
      } else if (v->is_array() &&
                 std::all_of(v->begin(), v->end(), [](const json& a) { return a.is_string(); })) {
        out.authors = v->get<std::vector<std::string>>();
      } else {
        fail("'author' must be a string or a list of strings, got " + v->dump());
      }
    }
    if (const auto v = root.find("ref_max_score");
        v != root.end() && !v->is_null() && !out.expert_clean_return)
      out.expert_clean_return = number(*v, "ref_max_score");
    if (const auto v = root.find("ref_min_score");
        v != root.end() && !v->is_null() && !out.random_return)
      out.random_return = number(*v, "ref_min_score");
  }

 private:
  std::string source_;
};

}  // namespace

bool is_minari_dataset_id(const std::string& id) {
  // Minari's DATASET_ID_RE (minari/dataset/minari_dataset.py) with the version made compulsory:
  // parse_dataset_id calls int() on it. Python's \w is Unicode-aware; ASCII is a subset.
  static const std::regex pattern(R"(^(?:([-_\w][-_\w/]*[-_\w]+)/)?([-_\w]+?)-v(\d+)$)");
  return std::regex_match(id, pattern);
}

std::string minari_id_part(const std::string& text, bool drop_version) {
  static const std::regex version_suffix("-v[0-9]+$");
  const std::string base = drop_version ? std::regex_replace(text, version_suffix, "") : text;
  std::string out;
  for (char c : base) {
    const auto u = static_cast<unsigned char>(c);
    out += std::isalnum(u) || c == '_' || c == '-' ? static_cast<char>(std::tolower(u)) : '-';
  }
  return out;
}

std::string metadata_to_json(const DatasetMetadata& m) {
  const DatasetProvenance& p = m.provenance;
  auto optional = [](const std::optional<double>& v) { return v ? ordered(*v) : ordered(); };
  ordered provenance = {{"env_name", p.env_name},
                        {"env_params", p.env_params},
                        {"expert", p.expert},
                        {"noise", p.noise},
                        {"seed", p.seed},
                        {"expert_clean_return", optional(p.expert_clean_return)},
                        {"clean_episodes", p.clean_episodes},
                        {"random_return", optional(p.random_return)},
                        {"random_episodes", p.random_episodes},
                        {"ilpo_version", p.ilpo_version},
                        {"created", p.created}};
  // Minari's keys first, in the order its own writer leaves them.
  ordered root = {{"total_episodes", m.total_episodes},
                  {"total_steps", m.total_steps},
                  {"data_format", "hdf5"},
                  {"jpeg_encoding", false},  // frames are raw uint8 arrays, never JPEG
                  {"observation_space", serialize_observation_space(m.env_spec.observation_space)},
                  {"action_space", python_dumps(ordered({{"type", "Discrete"},
                                                         {"dtype", "int64"},
                                                         {"start", 0},
                                                         {"n", m.env_spec.num_actions}}))},
                  {"env_spec", serialize_env_spec(m.env_spec, p.env_params)},
                  {"dataset_id", p.dataset_id},
                  {"minari_version", kMinariFormatVersion},
                  {"author", p.authors},
                  {"algorithm_name", p.algorithm_name},
                  {"code_permalink", p.code_permalink},
                  {"description", p.description}};
  if (p.random_return && p.expert_clean_return) {
    root["ref_min_score"] = *p.random_return;
    root["ref_max_score"] = *p.expert_clean_return;
    if (p.random_episodes == p.clean_episodes)
      root["num_episodes_average_score"] = p.clean_episodes;
  }
  root["provenance"] = provenance;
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
  m.env_spec.observation_space = reader.observation_space(root, m.stored_observation_dtype);
  m.env_spec.num_actions = reader.num_actions(root);
  reader.env_spec(root, m);
  reader.provenance(root, m);
  reader.minari_fields(root, m);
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
