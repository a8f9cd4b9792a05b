#pragma once
// The subcommands of `forage`. Each lives in its own cmd_<name>.cpp and adds itself to the
// application; commands.cpp lists them.
#include <CLI/CLI.hpp>

namespace forage::cli {

void add_run_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_neat_command(CLI::App& app);
// `evolve` and one subcommand per algorithm that has a trainer.
void add_evolve_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_view_command(CLI::App& app);
void add_stats_command(CLI::App& app);

// Parses and runs a command line; returns the process exit status (2 for bad input).
int run_command_line(int argc, char** argv);

}  // namespace forage::cli
