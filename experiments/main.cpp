// The `ilpo` command line: one subcommand per file under experiments/cli/. Exit status: 0 done,
// 1 internal error or failed run, 2 bad input (ilpo::InputError, command-line errors), 3 a
// diverged run; `ilpo run` and `ilpo sweep` add 130 / 143 for SIGINT / SIGTERM.
#include "experiments/cli/commands.h"

int main(int argc, char** argv) {
  return ilpo::cli::run_command_line(
      argc, argv, "ilpo: imitation learning from observation (ILPO, LAPO, BC, BCO) with LibTorch");
}
