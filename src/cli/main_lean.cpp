// kyvadlo: an offline renderer of pendulum dynamics. The command line is a thin layer over the
// stage libraries; errors in what the user asked for exit with status 2, failures of a
// computation with status 1.
//
// This executable links only the simulation stage: `period`, `simulate`, `spectrum` and
// `stability` run here and start in a few milliseconds (the whole renderer links ~150 shared libraries, Cairo,
// Pango and libav* among them, which take far longer to load before main). Every other command line
// is handed, unchanged, to kyvadlo-full beside this executable.
#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "core/interrupt.hpp"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

int main(int argc, char** argv) {
    // Held from the first instruction to the handlers of whichever executable does the work
    // (run_cli installs them, here or in kyvadlo-full after exec): a signal in between waits.
    kyvadlo::block_interrupts_for_exec();
    const std::string_view cmd = argc > 1 ? argv[1] : "";
    if (cmd == "period" || cmd == "simulate" || cmd == "spectrum" || cmd == "stability")
        return kyvadlo::cli::run_cli(argc, argv, [](CLI::App& app) {
            kyvadlo::cli::add_period_command(app);
            kyvadlo::cli::add_simulate_command(app);
            kyvadlo::cli::add_spectrum_command(app);
            kyvadlo::cli::add_stability_command(app);
        });
    char self[PATH_MAX] = {0};
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    std::string full = n > 0 ? std::string(self, std::size_t(n)) : std::string(argv[0]);
    full = full.substr(0, full.rfind('/') + 1) + "kyvadlo-full";
    ::execv(full.c_str(), argv);
    std::fprintf(stderr, "kyvadlo: internal error: cannot run %s: %s\n", full.c_str(), std::strerror(errno));
    return 1;
}
