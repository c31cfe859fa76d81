#include "experiments/config/config_schema.h"

#include <algorithm>
#include <sstream>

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

const std::vector<ConfigKey>& config_schema() {
  using T = KeyType;
  static const std::vector<ConfigKey> schema = {
      {"name", T::Name, "\"\"",
       "run name, one folder name of [A-Za-z0-9._+-]; empty: the config file's name"},
      {"method",
       T::Choice,
       "ilpo",
       "the method to run",
       {},
       {},
       {"ilpo", "bc", "bco", "random", "expert"}},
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
       "greedy episodes per evaluation, run as one batch (paper: 10)", 1, 100000},
      {"schedule.train_episode_steps", T::Int, "0",
       "end online-phase episodes after this many steps, for every method (0: the env's own "
       "limit; evaluation always keeps it)",
       0, 1e9},
      {"schedule.reset_at_eval", T::Bool, "false",
       "end the online-phase episode at every evaluation, for every method (the authors' code "
       "evaluates in the training env and resets it after)"},

      {"ilpo.latent_actions", T::Int, "0",
       "|Z|, the number of latent actions; 0: the env's action count", 0, 1024},
      {"ilpo.net",
       T::Choice,
       "mlp",
       "network family (conv: the paper's image networks)",
       {},
       {},
       {"mlp", "conv"}},
      {"ilpo.skip_connections", T::Bool, "true",
       "conv: U-Net skips from E_p's levels into G (off: the appendix's plain bottleneck)"},
      {"ilpo.state_action_layer", T::Bool, "false",
       "mlp G: a linear FC after concatenating z's embedding and E_p(s), as in the authors' code "
       "(trains through autograd)"},
      {"ilpo.init",
       T::Choice,
       "default",
       "initial weights of every ILPO network: default (LibTorch's) or authors (the authors' code: "
       "Glorot-uniform FC weights, N(0, 0.02) conv filters, zero biases)",
       {},
       {},
       {"default", "authors"}},
      {"ilpo.epochs", T::Int, "5",
       "epochs of step 1 over the demonstrations (paper: 1000; its code: 100)", 1, 100000},
      {"ilpo.batch_size", T::Int, "32", "step-1 minibatch size", 1, 1e6},
      {"ilpo.lr", T::Double, "2e-4", "step-1 Adam learning rate", 0, 1},
      {"ilpo.beta1", T::Double, "0.5", "step-1 Adam beta1", 0, 0.999999},
      {"ilpo.normalize", T::Bool, "false",
       "standardise states and deltas by the dataset's statistics in step 1"},
      {"ilpo.step1_restarts", T::Int, "1",
       "train step 1 this many times from different initial weights and keep the model with the "
       "lowest validation L_min + L_exp (catches a latent policy collapsed onto one latent)",
       1, 100},
      {"ilpo.step1_checkpoint", T::String, "\"\"",
       "reuse this step-1 checkpoint instead of training step 1"},
      {"ilpo.share_step1", T::Bool, "false",
       "train step 1 once (first seed) and reuse it for every seed's step 2"},
      {"ilpo.remap_batch_size", T::Int, "32",
       "step-2 minibatch size (updates start once the buffer holds one)", 1, 1e6},
      {"ilpo.remap_lr", T::Double, "2e-3", "step-2 Adam learning rate", 0, 1},
      {"ilpo.epsilon", T::Double, "0.2", "probability of a random action while learning online", 0,
       1},
      {"ilpo.remap_importance_weights", T::Bool, "false",
       "step 2: weight each remap row by 1 / P(its action under the epsilon-greedy policy), so the "
       "remap learns which action yields a latent, not which one the greedy policy repeats"},
      {"ilpo.outcome_memory", T::Bool, "false",
       "step 2: remember how well each tried action's outcome fitted the latent policy at the "
       "states visited, take a known action that fitted as well as a typical demonstration, "
       "else try an untried one (the remap decides elsewhere)"},
      {"ilpo.remap_fitting_rows", T::Bool, "false",
       "step 2 with ilpo.outcome_memory: the remap learns only from transitions whose outcome "
       "fitted the latent policy as well as a typical demonstration"},
      {"ilpo.reset_on_misfit", T::Bool, "false",
       "step 2 with ilpo.outcome_memory: end the training episode after a transition that did not "
       "fit the latent policy at a state with actions still untried (resets are free)"},
      {"ilpo.act",
       T::Choice,
       "argmax_latent",
       "greedy action: argmax_latent (the remap's best action for the likeliest latent) or "
       "marginal (the best action of sum_z pi(z|s) remap(a|z,s))",
       {},
       {},
       {"argmax_latent", "marginal"}},
      {"ilpo.label_distance",
       T::Choice,
       "auto",
       "closest-latent labelling: distance in state or E_p space (auto: E_p for images)",
       {},
       {},
       {"auto", "state", "embedding"}},

      {"bc.epochs", T::Int, "10",
       "BC: passes over the demonstrations' (s, a) pairs (networks: ilpo.net)", 0, 100000},
      {"bc.batch_size", T::Int, "32", "BC: minibatch size", 1, 1e6},
      {"bc.lr", T::Double, "2e-4", "BC: Adam learning rate (beta1 0.5, as ILPO's step 1)", 0, 1},
      {"bc.normalize", T::Bool, "true",
       "BC: standardise states by the demonstrations' mean and std"},

      {"bco.pre_interactions", T::Int, "50",
       "BCO: random-action interactions before the first training (paper: |I_pre|)", 1, 1e9},
      {"bco.steps_per_iteration", T::Int, "50",
       "BCO: policy interactions between retrainings, alpha*|I_pre| (paper's code: 50)", 1, 1e9},
      {"bco.inverse_updates", T::Int, "500",
       "BCO: inverse-model Adam steps per retraining (paper's code: 10000)", 0, 1e9},
      {"bco.policy_updates", T::Int, "500",
       "BCO: policy Adam steps per retraining (paper's code: 10000)", 0, 1e9},
      {"bco.batch_size", T::Int, "32", "BCO: minibatch size of both networks", 1, 1e6},
      {"bco.lr", T::Double, "1e-3", "BCO: Adam learning rate of both networks", 0, 1},
      {"bco.epsilon", T::Double, "0.2",
       "BCO: probability of a random action after the random phase", 0, 1},
      {"bco.normalize", T::Bool, "true",
       "BCO: standardise states by the demonstrations' state mean and std"},
  };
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
        << "(experiments/config/config_schema.cpp); a test fails when this file is out of date.\n"
        << "Keys are nested YAML maps (`ilpo: {epochs: 5}`) or dotted on the command line\n"
        << "(`--set ilpo.epochs=5`). A file may start from another with `base: FILE` (relative\n"
        << "to it): its keys override the base's, `env.params` entries merge one by one, and\n"
        << "the base's `name` is not inherited.\n\n"
        << "| key | type | default | allowed | meaning |\n| --- | --- | --- | --- | --- |\n";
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
