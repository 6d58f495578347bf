// Each subcommand registers itself on the application and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>

namespace kyvadlo::cli {

// The groups each executable registers (command_table.hpp says which runs where).
// period, simulate, spectrum, stability: every executable.
void add_simulation_commands(CLI::App& app);

void add_period_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_spectrum_command(CLI::App& app);
void add_stability_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_accuracy_bench(CLI::App& bench);  // under `bench`
void add_hard_cases_bench(CLI::App& bench);  // under `bench`
// add_render_commands: render_args.hpp
void add_compare_command(CLI::App& app);
void add_chaos_commands(CLI::App& app);
void add_bifurcation_command(CLI::App& app);  // the driven pendulum
void add_explain_command(CLI::App& app);
void add_list_command(CLI::App& app);  // reads folder names only: `kyvadlo` runs it

// Set by a command whose outcome is not an error but not success either (compare: 1).
extern int exit_status;

}  // namespace kyvadlo::cli
