#pragma once
/// `ilpo collect`: records demonstrations of an expert into a dataset in the Minari layout.
///
///     ilpo collect --env NAME [--env-param k=v,...] [--expert scripted] --steps N
///                  [--noise 0.25] [--seed 0] [--clean-episodes 20] --out DIR [--overwrite]
///
/// Progress goes to stderr as one line that redraws itself (when stderr is a terminal; otherwise
/// only the final state is printed once); the summary (episodes, steps, mean return ± std, the
/// expert's clean return) goes to stdout. Bad input throws ilpo::InputError.

namespace CLI {
class App;
}

namespace ilpo::cli {

/// Registers the `collect` subcommand on `app`; it runs from the subcommand's callback.
void add_collect_command(CLI::App& app);

}  // namespace ilpo::cli
