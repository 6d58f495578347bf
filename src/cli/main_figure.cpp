// kyvadlo-figure: render, gallery and explain without the encoding stage or the image
// comparison (no libav*, librsvg or poppler to load). `kyvadlo` hands those commands here; a
// render that needs the encoding stage (an animation among its scenes, or --shard) is handed on
// to kyvadlo-full with the same command line, after its scenes are parsed and before anything
// is written or printed.
#include "cli/commands.hpp"
#include "cli/render_args.hpp"
#include "cli/run.hpp"
#include "core/interrupt.hpp"

#include <cstdlib>

namespace {

char** command_line = nullptr;

void hand_over() {
    // Blocked first, so that a signal now waits for kyvadlo-full's handlers; one caught while the
    // scenes were parsed stops the run here, as kyvadlo-full would (130).
    kyvadlo::block_interrupts_for_exec();
    kyvadlo::throw_if_interrupted();
    kyvadlo::cli::exec_beside("kyvadlo-full", command_line);
    std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
    command_line = argv;
    return kyvadlo::cli::run_cli(argc, argv, [](CLI::App& app) {
        kyvadlo::cli::add_render_commands(app, {.hand_over = hand_over, .render = nullptr, .add_merge = nullptr});
        kyvadlo::cli::add_explain_command(app);
    });
}
