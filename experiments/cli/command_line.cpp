// The whole `ilpo` command line as a function, so that a program of your own can register its
// environments, experts and methods and then offer every subcommand with them (docs/extending.md).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "base/input_error.h"
#include "experiments/cli/commands.h"
#include "ilpo/methods/divergence.h"

namespace ilpo::cli {

int run_command_line(int argc, char** argv, const std::string& description) {
  CLI::App app{description};
  app.require_subcommand(1);
  add_all_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), 2);
  } catch (const methods::DivergenceError& e) {
    std::fprintf(stderr, "ilpo: diverged: %s\n", e.what());
    return 3;
  } catch (const InputError& e) {
    std::fprintf(stderr, "ilpo: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ilpo: internal error: %s\n", e.what());
    return 1;
  } catch (...) {  // a library's own exception type: still a message, never std::terminate
    std::fprintf(stderr, "ilpo: internal error: unknown exception\n");
    return 1;
  }
  return exit_status();
}

}  // namespace ilpo::cli
