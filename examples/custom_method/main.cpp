// my_ilpo: ilpo's whole command line (run, sweep, envs list, methods list, ...) with this
// program's environment, expert and method registered first.
#include "experiments/cli/commands.h"
#include "plugins.h"

int main(int argc, char** argv) {
  line_walk::register_plugins();
  return ilpo::cli::run_command_line(
      argc, argv,
      "my_ilpo: ilpo with LineWalk-v0 and the lookahead method (examples/custom_method)");
}
