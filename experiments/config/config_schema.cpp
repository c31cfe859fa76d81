#include "experiments/config/config_schema.h"

#include <algorithm>
#include <sstream>

#include "ilpo/methods/method_registry.h"

namespace ilpo::config {

const char* to_string(KeyType type) {
  switch (type) {
    case KeyType::Int:
      return "int";
    case KeyType::Double:
      return "float";
    case KeyType::Bool:
      return "bool";
    case KeyType::String:
      return "string";
    case KeyType::Name:
      return "name";
    case KeyType::Choice:
      return "choice";
    case KeyType::Seeds:
      return "seeds";
    case KeyType::StringMap:
      return "map";
  }
  return "?";
}

namespace {

KeyType key_type(methods::OptionType type) {
  switch (type) {
    case methods::OptionType::Int:
      return KeyType::Int;
    case methods::OptionType::Double:
      return KeyType::Double;
    case methods::OptionType::Bool:
      return KeyType::Bool;
    case methods::OptionType::String:
      return KeyType::String;
    case methods::OptionType::Choice:
      return KeyType::Choice;
  }
  return KeyType::String;
}

/// The keys every run has, whatever its method; each method's section follows them.
std::vector<ConfigKey> general_keys(const methods::MethodRegistry& methods) {
  using T = KeyType;
  return {
      {"name", T::Name, "\"\"",
       "run name, one folder name of [A-Za-z0-9._+-]; empty: the config file's name"},
      {"method",
       T::Choice,
       "ilpo",
       "the method to run (ilpo methods list)",
       {},
       {},
       methods.names()},
      {"seeds", T::Seeds, "[0]", "seeds to run: a list, or a count N meaning 0..N-1"},
      {"device",
       T::Choice,
       "cpu",
       "where networks run; auto picks cuda when available",
       {},
       {},
       {"cpu", "cuda", "auto"}},
      {"threads", T::Int, "1",
       "LibTorch intra-op threads per process (1 is fastest for small nets)", 1, 256},
      {"ensemble",
       T::Choice,
       "auto",
       "train ILPO step 1 of a run's seeds as one batched network (mlp nets, 2+ seeds); auto: "
       "only off the CPU, where seed by seed is faster (docs/performance.md); step 2, BC and "
       "BCO run seed by seed",
       {},
       {},
       {"auto", "true", "false"}},

      {"net",
       T::Choice,
       "mlp",
       "network family of every method (conv: the paper's image networks)",
       {},
       {},
       {"mlp", "conv"}},
      {"ilpo.net", T::Choice, "mlp", "the older name of `net`", {}, {}, {"mlp", "conv"}, "net"},

      {"env.name", T::String, "CartPole-v1", "registered environment (ilpo envs list)"},
      {"env.params", T::StringMap, "{}", "environment parameters, e.g. {max_episode_steps: 200}"},

      {"demos.path", T::String, "\"\"", "an existing Minari-layout dataset; empty: generate one"},
      {"demos.generate.expert", T::String, "scripted", "expert that generates the demonstrations"},
      {"demos.generate.steps", T::Int, "50000",
       "demonstration transitions to record (whole episodes)", 1, 1e9},
      {"demos.generate.noise", T::Double, "0.25",
       "probability of a uniformly random action in the demonstrations", 0, 1},
      {"demos.generate.seed", T::Int, "0", "seed of the demonstration episodes and noise", 0, 1e15},
      {"demos.cache_dir", T::String, "demos",
       "where generated datasets are cached, keyed by their settings"},
      {"demos.validation_fraction", T::Double, "0.1",
       "fraction of demonstration episodes held out for validation", 0, 0.9},

      {"schedule.interactions", T::Int, "1000",
       "environment interactions of the online phase (paper: 1000)", 0, 1e9},
      {"schedule.eval_every", T::Int, "50", "evaluate every this many interactions (paper: 50)", 1,
       1e9},
      {"schedule.eval_episodes", T::Int, "10",
       "evaluation episodes per evaluation, run as one batch (paper: 10)", 1, 100000},
      {"schedule.eval_epsilon", T::Double, "0",
       "probability of a uniformly random action instead of the method's at each evaluation step "
       "(0: greedy evaluation; the ILPO authors' code: 0.1); also for the score's reference "
       "returns",
       0, 1},
      {"schedule.eval_max_steps", T::Int, "0",
       "end evaluation episodes after this many steps, their return so far counted (0: the env's "
       "own limit; the ILPO authors' code: 200); also for the score's reference returns",
       0, 1e9},
      {"schedule.greedy_eval_episodes", T::Int, "0",
       "also evaluate greedily (no random actions, the env's own limit) at every evaluation, with "
       "this many episodes, into the curve columns greedy_return_mean and greedy_return_std (0: "
       "not): a second protocol from the same training run",
       0, 100000},
      {"schedule.train_episode_steps", T::Int, "0",
       "end online-phase episodes after this many steps, for every method (0: the env's own "
       "limit; evaluation has schedule.eval_max_steps)",
       0, 1e9},
      {"schedule.reset_at_eval", T::Bool, "false",
       "end the online-phase episode at every evaluation, for every method (the authors' code "
       "evaluates in the training env and resets it after)"},

  };
}

std::vector<ConfigKey> build_schema(const methods::MethodRegistry& methods) {
  std::vector<ConfigKey> schema = general_keys(methods);
  for (const auto& method : methods.registrations())
    for (const auto& option : method.options)
      schema.push_back({method.name + "." + option.key, key_type(option.type), option.default_yaml,
                        option.doc, option.min, option.max, option.choices});
  return schema;
}

}  // namespace

const std::vector<ConfigKey>& config_schema() {
  // Built from the method registry, again whenever a method has been registered since.
  static std::vector<ConfigKey> schema;
  static size_t built_for = static_cast<size_t>(-1);
  const methods::MethodRegistry& methods = methods::method_registry();
  if (built_for != methods.generation()) {
    schema = build_schema(methods);
    built_for = methods.generation();
  }
  return schema;
}

const ConfigKey* find_key(const std::string& path) {
  for (const auto& key : config_schema())
    if (key.path == path) return &key;
  return nullptr;
}

namespace {
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string nearest_key(const std::string& path) {
  std::string best;
  size_t best_distance = SIZE_MAX;
  for (const auto& key : config_schema()) {
    // Compare with the whole path and with its last component, so "epoch" finds "ilpo.epochs".
    const std::string last = key.path.substr(key.path.rfind('.') + 1);
    const size_t d = std::min(edit_distance(path, key.path), edit_distance(path, last) + 1);
    if (d < best_distance) best_distance = d, best = key.path;
  }
  return best;
}

bool is_valid_run_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '+' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string describe_allowed(const ConfigKey& key) {
  std::ostringstream out;
  if (!key.choices.empty()) {
    for (size_t i = 0; i < key.choices.size(); ++i) out << (i ? " | " : "") << key.choices[i];
  } else if (key.min || key.max) {
    out << (key.min ? std::to_string(*key.min) : "-inf") << " .. "
        << (key.max ? std::to_string(*key.max) : "inf");
    std::string text = out.str();
    // Trim "1.000000" to "1" for readability.
    auto trim = [](std::string s) {
      std::string r;
      std::stringstream in(s);
      for (std::string word; in >> word;) {
        if (word.find('.') != std::string::npos && word != "..") {
          while (!word.empty() && word.back() == '0') word.pop_back();
          if (!word.empty() && word.back() == '.') word.pop_back();
        }
        r += (r.empty() ? "" : " ") + word;
      }
      return r;
    };
    return trim(text);
  } else if (key.type == KeyType::Seeds) {
    out << "non-empty list of distinct ints >= 0, or a count >= 1";
  } else if (key.type == KeyType::Name) {
    out << "letters, digits and . _ + -; not . or ..";
  }
  return out.str();
}

std::string describe_schema(bool markdown) {
  std::ostringstream out;
  if (markdown) {
    out << "# Experiment config keys\n\n"
        << "Generated by `ilpo config describe --markdown` from the table the validator uses\n"
        << "(the general keys in experiments/config/config_schema.cpp, then each method's\n"
        << "section from its registration, whose defaults are its option struct's); a test\n"
        << "fails when this file is out of date.\n"
        << "Keys are nested YAML maps (`ilpo: {epochs: 5}`) or dotted on the command line\n"
        << "(`--set ilpo.epochs=5`). A file may start from another with `base: FILE` (relative\n"
        << "to it): its keys override the base's, `env.params` entries merge one by one, and\n"
        << "the base's `name` is not inherited.\n\n"
        << "The methods (`method:`), each with its own section of keys below:\n\n"
        << "| method | learns from | description |\n| --- | --- | --- |\n";
    for (const auto& m : methods::method_registry().registrations())
      out << "| `" << m.name << "` | " << methods::to_string(m.demonstrations) << " | "
          << m.description << " |\n";
    out << "\n| key | type | default | allowed | meaning |\n| --- | --- | --- | --- | --- |\n";
    // A choice list's separators would end the table cell: Markdown wants them escaped.
    const auto cell = [](std::string text) {
      for (size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
        text.replace(at, 1, "\\|");
      return text;
    };
    for (const auto& k : config_schema())
      out << "| `" << k.path << "` | " << to_string(k.type) << " | `" << k.default_yaml << "` | "
          << cell(describe_allowed(k)) << " | " << cell(k.doc) << " |\n";
  } else {
    for (const auto& k : config_schema()) {
      out << k.path << " (" << to_string(k.type) << ", default " << k.default_yaml;
      const std::string allowed = describe_allowed(k);
      if (!allowed.empty()) out << ", " << allowed;
      out << ")\n    " << k.doc << "\n";
    }
  }
  return out.str();
}

}  // namespace ilpo::config
