// Each subcommand registers itself on the application and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>

namespace kyvadlo::cli {

void add_period_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_stability_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_render_commands(CLI::App& app);

}  // namespace kyvadlo::cli
