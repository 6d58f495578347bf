// kyvadlo: an offline renderer of pendulum dynamics. The command line is a thin layer over the
// stage libraries; errors in what the user asked for exit with status 2, failures of a
// computation with status 1.
//
// This executable links only the simulation stage: `period`, `simulate`, `spectrum`,
// `stability` and `list` run here and start in a few milliseconds, and so does every command
// line that only asks for text (help, --version, explain's topics: front_texts.hpp). Other
// `render`, `gallery` and `explain` lines are handed, unchanged, to kyvadlo-figure beside this
// executable (the scene and drawing stages: Cairo, Pango, libpng), every other command line to
// kyvadlo-full (also libav*, librsvg and poppler, ~150 shared libraries that take far longer to
// load before main).
#include "cli/command_table.hpp"
#include "cli/commands.hpp"
#include "cli/front_texts.hpp"
#include "cli/run.hpp"
#include "core/interrupt.hpp"


int main(int argc, char** argv) {
    // Held from the first instruction to the handlers of whichever executable does the work
    // (run_cli installs them, here or in the executable exec'd): a signal in between waits.
    kyvadlo::block_interrupts_for_exec();
    // Help, the version and the scene reference: printed here, as the executables that hold
    // those commands print them.
    if (const auto* text = kyvadlo::cli::front_text_for(argc, argv)) {
        kyvadlo::unblock_interrupts();
        return kyvadlo::cli::print_front_text(*text, argv[0]);
    }
    const auto home = kyvadlo::cli::home_of(argc > 1 ? argv[1] : "");
    if (home == kyvadlo::cli::executable::front)
        return kyvadlo::cli::run_cli(argc, argv, [](CLI::App& app) {
            kyvadlo::cli::add_simulation_commands(app);
            kyvadlo::cli::add_list_command(app);
        });
    kyvadlo::cli::exec_beside(home == kyvadlo::cli::executable::figure ? "kyvadlo-figure" : "kyvadlo-full", argv);
    return 1;
}
