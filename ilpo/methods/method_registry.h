#pragma once
/// Methods by name, registered next to their own code the way environments and experts are
/// (envs/registry.h, envs/experts/expert.h): a name, a one-line description, what demonstrations
/// the method reads, its config section (bound to its option struct, method_options.h), its
/// checks and its factory. The config schema, the runner and the sweep know methods only
/// through these registrations, so a new method is one folder plus one registration call
/// (builtin_methods.cpp, or `method_registry().add(...)` from your own program before it loads a
/// config; docs/extending.md).
///
/// Registration is an explicit call, never a static initialiser: the linker drops unreferenced
/// objects from static libraries. No LibTorch here: the config layer includes this header.

#include <any>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "envs/env_spec.h"
#include "ilpo/methods/method.h"
#include "ilpo/methods/method_options.h"
#include "ilpo/nets/net_kind.h"

namespace ilpo::data {
struct TransitionSplit;
}

namespace ilpo::methods {

class SavedPolicy;  // saved_policy.h

/// What a method learns from, which decides whether a run loads demonstrations at all.
enum class DemonstrationUse {
  None,              ///< random, expert
  StatesOnly,        ///< ILPO, BCO: the actions are never read (except by diagnostic metrics)
  StatesAndActions,  ///< BC
};
const char* to_string(DemonstrationUse use);

/// Settings every method shares: the config's top-level `net`, `threads` and `device`.
struct CommonSettings {
  nets::NetKind net_kind = nets::NetKind::Mlp;
  int threads = 1;
  std::string device = "cpu";
};

/// What a method's validation sees when a config loads, before any demonstration is read.
struct ConfigContext {
  const envs::EnvSpec& spec;
  bool generates_demonstrations = false;  ///< demos.path is empty
  int64_t generated_steps = 0;            ///< demos.generate.steps
  double validation_fraction = 0.0;       ///< demos.validation_fraction
};

/// A run's demonstrations as a method's factory gets them (see runner::RunDemonstrations).
struct MethodDemonstrations {
  const data::TransitionSplit* split = nullptr;  ///< null for methods that use none
  std::string dataset_dir;
  /// Images with `streams_images`: the training episodes stay in the file (split->train empty).
  bool streamed = false;
  std::vector<int64_t> streamed_train_episodes;
};

/// Everything one seed's method is built from, besides its options.
struct MethodSetup {
  const envs::EnvSpec& spec;
  const MethodDemonstrations& demonstrations;
  uint64_t seed = 0;
  std::string expert;  ///< demos.generate.expert
};

/// Training the offline phase of several seeds at once (ILPO's step-1 ensemble): each seed's
/// result is written as `seed_dir(seed)`/offline_checkpoint_file, which that seed's run then
/// loads like a resumed one. `after_epoch` is called once per epoch and may throw to stop.
struct JointOfflineRequest {
  const envs::EnvSpec& spec;
  const data::TransitionSplit& demonstrations;
  std::vector<uint64_t> seeds;
  std::function<std::string(uint64_t)> seed_dir;
  std::function<void(uint64_t)> saved;
  std::function<void()> after_epoch;
};

struct MethodRegistration {
  std::string name;         ///< the config's `method` and the section of its keys
  std::string description;  ///< one line, for `ilpo methods list` and docs/config.md
  DemonstrationUse demonstrations = DemonstrationUse::None;
  bool acts_as_expert = false;  ///< needs demos.generate.expert to exist for the env
  /// Image demonstrations are streamed from the dataset file rather than loaded into memory.
  bool streams_images = false;

  /// The section's keys (empty for methods without options) and how a config fills them; set
  /// both with bind().
  std::vector<OptionDecl> options;
  std::function<std::any(const OptionSource&, const CommonSettings&)> read_options;
  /// Throws ilpo::InputError naming the key (`SECTION.KEY: ...`) for options that do not hold
  /// together or do not fit the environment. Optional.
  std::function<void(const std::any& options, const ConfigContext&)> validate;
  /// Called once the training demonstrations are loaded; throws InputError naming the key
  /// (without the config file, which the runner adds) when they cannot serve. Optional.
  std::function<void(const std::any& options, int64_t training_transitions, bool streamed)>
      check_training_set;
  std::function<std::unique_ptr<Method>(const std::any& options, const MethodSetup&)> make;

  /// The offline phase, for methods that save it (Method::save_offline): its file in a seed's
  /// folder, the section key naming a saved one to load instead of training, the key asking to
  /// train it once (first seed) for every seed, and a check that a saved one can be read
  /// (throws InputError), run before any result is written. Empty when unsupported.
  std::string offline_checkpoint_file;
  std::string offline_checkpoint_key;
  std::string share_offline_key;
  std::function<void(const std::string& path)> check_saved_offline;
  /// Joint training of several seeds' offline phases (config key `ensemble`). Both or neither.
  std::function<bool(const std::any& options, const envs::EnvSpec&)> can_train_offline_jointly;
  /// Returns, for the seeds whose training diverged (nothing written), the reason.
  std::function<std::map<uint64_t, std::string>(const std::any& options,
                                                const JointOfflineRequest&)>
      train_offline_jointly;

  /// The policy save_checkpoint writes, for `ilpo eval`, `ilpo envs render --policy` and the
  /// Python bridge (methods::load_policy, saved_policy.h): its file in a seed's folder, the
  /// format tag inside the file that names the method, and a loader that acts from it (on a
  /// device: "cpu", "cuda"; throws InputError). All three, or none for methods that save nothing.
  std::string policy_file;
  std::string policy_format;
  std::function<std::unique_ptr<SavedPolicy>(const std::string& path, const std::string& device)>
      load_policy;

  /// Declares the section from `keys`; `common(Options&, const CommonSettings&)` copies the
  /// shared settings into the struct.
  template <class Options, class Common>
  void bind(const OptionBinder<Options>& keys, Common common) {
    options = keys.decls();
    read_options = [keys, common](const OptionSource& source, const CommonSettings& shared) {
      Options read = keys.read(source);
      common(read, shared);
      return std::any(read);
    };
  }
};

/// The typed options inside a registration's std::any (std::bad_any_cast for another type).
template <class Options>
const Options& options_as(const std::any& options) {
  return std::any_cast<const Options&>(options);
}

class MethodRegistry {
 public:
  /// Throws std::logic_error for a second registration of a name, a name that cannot be a
  /// config section, or one without a factory.
  void add(MethodRegistration registration);
  /// Throws InputError for an unknown name, naming the registered ones.
  const MethodRegistration& find(const std::string& name) const;
  const MethodRegistration* find_or_null(const std::string& name) const;
  std::vector<std::string> names() const;
  /// A deque: a registration stays where it is while others are added.
  const std::deque<MethodRegistration>& registrations() const { return registrations_; }
  /// Grows with every add(); the config schema rebuilds itself when it changes.
  size_t generation() const { return registrations_.size(); }

 private:
  std::deque<MethodRegistration> registrations_;
};

/// The process-wide registry, with the built-in methods registered on first use.
MethodRegistry& method_registry();
/// Adds ilpo, bc, bco, random and expert (builtin_methods.cpp).
void register_builtin_methods(MethodRegistry& registry);

}  // namespace ilpo::methods
