#include "experiments/cli/commands.h"

#include "experiments/cli/collect_command.h"

namespace ilpo::cli {

namespace {
int g_exit_status = 0;
}

void set_exit_status(int status) {
  g_exit_status = status;
}
int exit_status() {
  return g_exit_status;
}

void add_all_commands(CLI::App& app) {
  add_version_flag(app);
  add_envs_command(app);
  add_methods_command(app);
  add_render_command(app);
  add_collect_command(app);
  add_run_command(app);
  add_config_command(app);
  add_sweep_command(app);
  add_eval_command(app);
  add_predictions_command(app);
  add_labels_command(app);
  add_bench_command(app);
}

}  // namespace ilpo::cli
