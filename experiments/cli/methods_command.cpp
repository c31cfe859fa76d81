// `ilpo methods list`: the registered methods, what they learn from, and their config keys.
#include <cstdio>

#include "experiments/cli/commands.h"
#include "experiments/config/config_schema.h"
#include "ilpo/methods/method_registry.h"

namespace ilpo::cli {

namespace {

void list_methods() {
  for (const auto& r : methods::method_registry().registrations()) {
    std::printf("%s  (learns from: %s)\n    %s\n", r.name.c_str(),
                methods::to_string(r.demonstrations), r.description.c_str());
    for (const auto& o : r.options) {
      const std::string path = r.name + "." + o.key;
      std::string allowed;
      if (const config::ConfigKey* key = config::find_key(path))
        allowed = config::describe_allowed(*key);
      std::printf("    %s = %s%s%s\n", path.c_str(), o.default_yaml.c_str(),
                  allowed.empty() ? "" : "  ", allowed.c_str());
    }
    if (!r.offline_checkpoint_file.empty())
      std::printf("    saves its offline phase as seed_S/%s (resumable%s)\n",
                  r.offline_checkpoint_file.c_str(),
                  r.train_offline_jointly ? "; trains several seeds jointly with `ensemble`" : "");
  }
}

}  // namespace

void add_methods_command(CLI::App& app) {
  auto* methods_cmd = app.add_subcommand("methods", "list the registered methods");
  methods_cmd->require_subcommand(1);
  methods_cmd->add_subcommand("list", "print every method, what it learns from and its config keys")
      ->callback(list_methods);
}

}  // namespace ilpo::cli
