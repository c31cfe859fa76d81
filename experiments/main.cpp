// The `ilpo` command line: one subcommand per file under experiments/cli/. Exit status: 0 done,
// 1 internal error or failed run, 2 bad input (ilpo::InputError, command-line errors), 3 a
// diverged run; `ilpo run` and `ilpo sweep` add 130 / 143 for SIGINT / SIGTERM.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>

#include "envs/input_error.h"
#include "experiments/cli/commands.h"
#include "ilpo/methods/divergence.h"

int main(int argc, char** argv) {
  CLI::App app{"ilpo: imitation learning from observation (ILPO, BC, BCO) with LibTorch"};
  app.require_subcommand(1);
  ilpo::cli::add_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), 2);
  } catch (const ilpo::methods::DivergenceError& e) {
    std::fprintf(stderr, "ilpo: diverged: %s\n", e.what());
    return 3;
  } catch (const ilpo::InputError& e) {
    std::fprintf(stderr, "ilpo: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ilpo: internal error: %s\n", e.what());
    return 1;
  } catch (...) {  // a library's own exception type: still a message, never std::terminate
    std::fprintf(stderr, "ilpo: internal error: unknown exception\n");
    return 1;
  }
  return ilpo::cli::exit_status();
}
