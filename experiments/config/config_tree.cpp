#include "experiments/config/config_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "base/input_error.h"

namespace ilpo::config {

namespace {

std::string where(const std::string& source, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return source;
  return source + ":" + std::to_string(mark.line + 1);
}

std::string scalar_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "null";
}

// The node of `key` itself in a map (its value's node has the value's line, not the key's).
YAML::Node key_node(const YAML::Node& map, const std::string& key) {
  for (const auto& item : map)
    if (item.first.Scalar() == key) return item.first;
  return {};
}

// Configs are a few kilobytes; the limit stops /dev/zero-like inputs from filling memory.
constexpr std::uintmax_t kMaxConfigBytes = 1 << 20;

std::string read_text(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  // Checked before opening: opening a FIFO for reading would block until a writer comes.
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(what + ": " + ec.message());
  if (fs::is_directory(status))
    throw InputError(what + ": it is a directory, expected a YAML file");
  if (fs::exists(status) && !fs::is_regular_file(status))
    throw InputError(what + ": not a regular file, expected a YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(what);
  std::string text;
  char buffer[16384];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<size_t>(in.gcount()));
    if (text.size() > kMaxConfigBytes)
      throw InputError(what + ": larger than " + std::to_string(kMaxConfigBytes) +
                       " bytes, which no config is");
  }
  if (in.bad()) throw InputError(what + ": read error");
  return text;
}

// yaml-cpp keeps both entries of a repeated key and a config would silently take the last.
void check_unique_keys(const YAML::Node& node, const std::string& source) {
  if (node.IsSequence()) {
    for (const auto& child : node) check_unique_keys(child, source);
  } else if (node.IsMap()) {
    std::vector<std::string> seen;
    for (const auto& item : node) {
      const std::string key = item.first.IsScalar() ? item.first.Scalar() : "";
      if (item.first.IsScalar() && std::find(seen.begin(), seen.end(), key) != seen.end())
        throw InputError(where(source, item.first) + ": key '" + key +
                         "' appears twice in one map");
      seen.push_back(key);
      check_unique_keys(item.second, source);
    }
  }
}

bool is_prefix_of_some_key(const std::string& prefix) {
  for (const auto& key : config_schema())
    if (key.path.rfind(prefix + ".", 0) == 0) return true;
  return false;
}

template <class T>
bool try_as(const YAML::Node& node, T& out) {
  if (!node.IsScalar()) return false;
  try {
    out = node.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace

ConfigTree::ConfigTree() : source_("<defaults>") {
  for (const auto& key : config_schema())
    if (key.alias_of.empty()) values_[key.path] = YAML::Load(key.default_yaml);
}

ConfigTree ConfigTree::load_file(const std::string& path, SweepBlock sweep) {
  return load(read_text(path, path + ": cannot open config file"), path, sweep, {});
}

ConfigTree ConfigTree::load_string(const std::string& yaml_text, const std::string& source,
                                   SweepBlock sweep) {
  return load(yaml_text, source, sweep, {});
}

ConfigTree ConfigTree::load_base(const YAML::Node& root, const std::string& source,
                                 std::vector<std::string> includers) {
  const YAML::Node base = root["base"];
  const std::string head = where(source, key_node(root, "base")) + ": key 'base': ";
  if (!base.IsScalar() || base.Scalar().empty())
    throw InputError(head + "expected the path of a config file, got " + scalar_text(base));
  namespace fs = std::filesystem;
  fs::path path(base.Scalar());
  if (path.is_relative()) path = fs::path(source).parent_path() / path;
  includers.push_back(fs::weakly_canonical(fs::absolute(source)).string());
  const std::string canonical = fs::weakly_canonical(fs::absolute(path)).string();
  if (std::find(includers.begin(), includers.end(), canonical) != includers.end())
    throw InputError(head + path.string() + " is already being read (a cycle of bases)");
  ConfigTree tree =
      load(read_text(path.string(), head + "cannot open config file " + path.string()),
           path.string(), SweepBlock::Extract, includers);
  if (!tree.sweep_block_.IsNull())
    throw InputError(head + path.string() + " holds a sweep block; a base must be a plain config");
  tree.values_.erase("name");  // not inherited: the derived file names its own runs
  tree.values_.emplace("name", YAML::Load(find_key("name")->default_yaml));
  tree.has_base_ = true;
  return tree;
}

ConfigTree ConfigTree::load(const std::string& yaml_text, const std::string& source,
                            SweepBlock sweep, std::vector<std::string> includers) {
  YAML::Node root;
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(yaml_text);
    for (size_t i = 1; i < documents.size(); ++i)
      if (!documents[i].IsNull())
        throw InputError(where(source, documents[i]) +
                         ": a second YAML document (after '---'); a config is one document");
    if (!documents.empty()) root = documents[0];
  } catch (const YAML::ParserException& e) {
    throw InputError(source + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  check_unique_keys(root, source);
  if (root.IsNull()) {  // an empty file: all defaults
    ConfigTree tree;
    tree.source_ = source;
    return tree;
  }
  if (!root.IsMap()) throw InputError(source + ": expected a map of config keys at the top level");
  ConfigTree tree = root["base"] ? load_base(root, source, std::move(includers)) : ConfigTree();
  tree.source_ = source;
  root.remove("base");
  if (const YAML::Node block = root["sweep"]) {
    if (sweep == SweepBlock::Reject) {
      throw InputError(where(source, key_node(root, "sweep")) +
                       ": this config holds a sweep block: run it with `ilpo sweep " + source +
                       "` (or remove the block to run the base config)");
    }
    tree.sweep_block_ = block;  // not cloned: a clone loses the line numbers errors cite
    root.remove("sweep");
  }
  tree.walk(root, "");
  return tree;
}

void ConfigTree::walk(const YAML::Node& node, const std::string& prefix) {
  for (const auto& item : node) {
    const std::string name = item.first.Scalar();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    const ConfigKey* schema_key = find_key(key);
    if (schema_key && schema_key->type == KeyType::StringMap && has_base_ && item.second.IsMap()) {
      // Over a base, a map's entries override the base's one by one, as --set KEY.NAME does.
      for (const auto& entry : item.second)
        apply_value(key + "." + entry.first.Scalar(), entry.second, where(source_, entry.first));
    } else if (schema_key) {
      set(key, item.second, where(source_, item.first));
    } else if (is_prefix_of_some_key(key)) {
      if (!item.second.IsMap())
        throw InputError(where(source_, item.first) + ": key '" + key +
                         "': expected a map of keys, got " + scalar_text(item.second));
      walk(item.second, key);
    } else {
      throw InputError(where(source_, item.first) + ": unknown key '" + key + "'; did you mean '" +
                       nearest_key(key) + "'? (ilpo config describe lists every key)");
    }
  }
}

void ConfigTree::set(const std::string& key, const YAML::Node& node, const std::string& at) {
  const ConfigKey& k = *find_key(key);
  // An older name is checked as itself (so the message names the key the file wrote) and
  // stored under the key it stands for.
  if (!k.alias_of.empty()) {
    set_checked(k, key, node, at);
    values_.erase(k.alias_of);
    values_.emplace(k.alias_of, YAML::Clone(node));
    return;
  }
  set_checked(k, key, node, at);
  // Replace the handle rather than assign through it: yaml-cpp's operator= writes into the node
  // the handle refers to, which a copied ConfigTree shares with its original.
  values_.erase(key);
  values_.emplace(key, YAML::Clone(node));
}

void ConfigTree::set_checked(const ConfigKey& k, const std::string& key, const YAML::Node& node,
                             const std::string& at) const {
  const std::string head = at + ": key '" + key + "': ";
  auto check_range = [&](double v) {
    if (!std::isfinite(v))
      throw InputError(head + "expected a finite number, got " + scalar_text(node));
    if ((k.min && v < *k.min) || (k.max && v > *k.max))
      throw InputError(head + "value " + scalar_text(node) + " outside the allowed range " +
                       describe_allowed(k));
  };
  switch (k.type) {
    case KeyType::Int: {
      int64_t v;
      if (!try_as(node, v))
        throw InputError(head + "expected an integer, got " + scalar_text(node));
      check_range(static_cast<double>(v));
      break;
    }
    case KeyType::Double: {
      double v;
      if (!try_as(node, v)) throw InputError(head + "expected a number, got " + scalar_text(node));
      check_range(v);
      break;
    }
    case KeyType::Bool: {
      bool v;
      if (!try_as(node, v))
        throw InputError(head + "expected true or false, got " + scalar_text(node));
      break;
    }
    case KeyType::String:
      if (!node.IsScalar() && !node.IsNull())
        throw InputError(head + "expected a string, got " + scalar_text(node));
      break;
    case KeyType::Name:
      if (node.IsNull() || (node.IsScalar() && node.Scalar().empty())) break;
      if (!node.IsScalar() || !is_valid_run_name(node.Scalar()))
        throw InputError(head + "expected a run name (" + describe_allowed(k) + "), got '" +
                         scalar_text(node) + "'");
      break;
    case KeyType::Choice: {
      const std::string v = node.IsScalar() ? node.Scalar() : "";
      bool ok = false;
      for (const auto& c : k.choices) ok = ok || c == v;
      if (!ok)
        throw InputError(head + "expected one of " + describe_allowed(k) + ", got " +
                         scalar_text(node));
      break;
    }
    case KeyType::Seeds: {
      int64_t count;
      if (try_as(node, count)) {
        if (count < 1)
          throw InputError(head + "a seed count must be >= 1, got " + scalar_text(node));
      } else if (node.IsSequence()) {
        if (node.size() == 0) throw InputError(head + "the seed list is empty");
        std::vector<int64_t> seen;
        for (const auto& s : node) {
          int64_t v;
          if (!try_as(s, v) || v < 0)
            throw InputError(head + "seeds must be integers >= 0, got " + scalar_text(s));
          // A seed twice would run twice and write its curve rows twice.
          if (std::find(seen.begin(), seen.end(), v) != seen.end())
            throw InputError(head + "seed " + std::to_string(v) + " appears twice");
          seen.push_back(v);
        }
      } else {
        throw InputError(head + "expected a list of seeds or a count, got " + scalar_text(node));
      }
      break;
    }
    case KeyType::StringMap:
      if (node.IsNull()) break;
      if (!node.IsMap()) throw InputError(head + "expected a map, got " + scalar_text(node));
      for (const auto& item : node)
        if (!item.second.IsScalar())
          throw InputError(head + "value of '" + item.first.Scalar() + "' must be a scalar, got " +
                           scalar_text(item.second));
      break;
  }
}

void ConfigTree::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "': expected key=value");
  const std::string key = assignment.substr(0, eq);
  YAML::Node node;
  try {
    node = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    throw InputError("--set '" + assignment + "': value is not valid YAML: " + e.msg);
  }
  apply_value(key, node, "--set");
}

void ConfigTree::apply_value(const std::string& key, const YAML::Node& node,
                             const std::string& at) {
  // env.params.NAME=value sets one entry of a map-typed key.
  for (const auto& k : config_schema()) {
    if (k.type == KeyType::StringMap && key.rfind(k.path + ".", 0) == 0) {
      YAML::Node map = YAML::Clone(values_[k.path]);
      if (!map.IsMap()) map = YAML::Node(YAML::NodeType::Map);
      map[key.substr(k.path.size() + 1)] = node;
      set(k.path, map, at);
      return;
    }
  }
  if (!find_key(key))
    throw InputError(at + ": unknown key '" + key + "'; did you mean '" + nearest_key(key) + "'?");
  set(key, node, at);
}

const YAML::Node& ConfigTree::value(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw std::logic_error("config key '" + key + "' is not in the schema");
  return it->second;
}

int64_t ConfigTree::get_int(const std::string& key) const {
  return value(key).as<int64_t>();
}
double ConfigTree::get_double(const std::string& key) const {
  return value(key).as<double>();
}
bool ConfigTree::get_bool(const std::string& key) const {
  return value(key).as<bool>();
}
std::string ConfigTree::get_string(const std::string& key) const {
  const YAML::Node& node = value(key);
  return node.IsNull() ? "" : node.Scalar();
}

std::vector<uint64_t> ConfigTree::get_seeds(const std::string& key) const {
  const YAML::Node& node = value(key);
  std::vector<uint64_t> seeds;
  if (node.IsScalar()) {
    for (int64_t s = 0; s < node.as<int64_t>(); ++s) seeds.push_back(static_cast<uint64_t>(s));
  } else {
    for (const auto& s : node) seeds.push_back(s.as<uint64_t>());
  }
  return seeds;
}

std::map<std::string, std::string> ConfigTree::get_map(const std::string& key) const {
  std::map<std::string, std::string> out;
  const YAML::Node& node = value(key);
  if (node.IsMap())
    for (const auto& item : node) out[item.first.Scalar()] = item.second.Scalar();
  return out;
}

std::string ConfigTree::to_yaml() const {
  YAML::Node root(YAML::NodeType::Map);
  for (const auto& [key, node] : values_) {
    std::vector<std::string> parts;
    std::stringstream in(key);
    for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
    // yaml-cpp nodes are handles: walk down by reassigning a handle to each child.
    YAML::Node cursor = root;
    for (size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!cursor[parts[i]]) cursor[parts[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node child = cursor[parts[i]];
      cursor.reset(child);
    }
    // A clone: assigning the tree's own node would merge its yaml-cpp memory (shared with every
    // copy of the tree a sweep makes, one per run) into root's, so a sweep of N runs spent
    // O(N^2) here (minutes for the 750 runs of Figure 3).
    cursor[parts.back()] = YAML::Clone(node);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace ilpo::config
