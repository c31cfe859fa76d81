#pragma once
/// Registration of the `ilpo` subcommands. Each add_* lives in its own file and runs its work in
/// a CLI11 callback; a command that finds a problem that is not an input error (a replay
/// mismatch, a failed run) reports it through set_exit_status.

#include <CLI/CLI.hpp>

#include <string>

namespace ilpo::cli {

/// Parses `argv` and runs the subcommand, with every environment, expert and method registered
/// so far; returns the exit status (documented in experiments/main.cpp). Bad input, divergence
/// and internal errors are reported in one line on stderr, never thrown.
int run_command_line(int argc, char** argv, const std::string& description);

void add_all_commands(CLI::App& app);  // every subcommand and --version

void add_version_flag(CLI::App& app);

void add_envs_command(CLI::App& app);
void add_methods_command(CLI::App& app);
void add_render_command(CLI::App& app);  // `envs render`; after add_envs_command
void add_bench_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_config_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_predictions_command(CLI::App& app);
void add_labels_command(CLI::App& app);
void add_sweep_command(CLI::App& app);

void set_exit_status(int status);
int exit_status();

}  // namespace ilpo::cli
