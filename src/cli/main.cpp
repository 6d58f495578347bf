// kyvadlo-full: every command. `kyvadlo` runs the simulation commands itself, hands the figure
// commands to kyvadlo-figure and every other command line to this executable (see
// main_lean.cpp); kyvadlo-figure hands on here what needs the encoding stage.
#include "cli/commands.hpp"
#include "cli/render_args.hpp"
#include "cli/run.hpp"

int main(int argc, char** argv) {
    return kyvadlo::cli::run_cli(argc, argv, [](CLI::App& app) {
        kyvadlo::cli::add_simulation_commands(app);
        kyvadlo::cli::add_bench_command(app);
        kyvadlo::cli::add_render_commands(app, kyvadlo::cli::full_video_part());
        kyvadlo::cli::add_list_command(app);
        kyvadlo::cli::add_compare_command(app);
        kyvadlo::cli::add_chaos_commands(app);
        kyvadlo::cli::add_bifurcation_command(app);
        kyvadlo::cli::add_explain_command(app);
    });
}
