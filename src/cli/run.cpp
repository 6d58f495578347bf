#include "cli/run.hpp"

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/quote.hpp"

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>

#include <fmt/format.h>

namespace kyvadlo::cli {

int exit_status = 0;

// Every message passes terminal_safe: whatever input it quotes, no control byte reaches the
// terminal (the places that quote input cut it short with quote_input as well).
int run_cli(int argc, char** argv, const std::function<void(CLI::App&)>& add_commands) {
    install_interrupt_handlers();
    CLI::App app{"kyvadlo: pendulum dynamics, exact where an exact answer exists"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("kyvadlo ") + KYVADLO_VERSION);
    add_commands(app);
    try {
        // A first word that is no command: say so, and what the commands are (CLI11 would only
        // say that one is required).
        if (argc > 1 && argv[1][0] != '-') {
            std::string names;
            bool known = false;
            for (const auto* c : app.get_subcommands([](const CLI::App*) { return true; })) {
                names += (names.empty() ? "" : ", ") + c->get_name();
                known = known || c->get_name() == argv[1];
            }
            if (!known) {
                fmt::print(stderr, "kyvadlo: error: '{}' is not a command; the commands: {} (see kyvadlo --help)\n", quote_input(argv[1]), names);
                return 2;
            }
        }
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        fmt::print(stderr, "kyvadlo: error: {} (see kyvadlo --help)\n", terminal_safe(e.what()));
        return 2;
    } catch (const interrupted& e) {
        fmt::print(stderr, "kyvadlo: {}\n", terminal_safe(e.what()));
        return 130;
    } catch (const value_error& e) {
        const std::string& n = e.name();
        fmt::print(stderr, "kyvadlo: error: {}{} {}: allowed: {}\n", n.starts_with("-") ? "" : "--", terminal_safe(n), quote_input(e.value()),
                   terminal_safe(e.allowed()));
        return 2;
    } catch (const usage_error& e) {
        fmt::print(stderr, "kyvadlo: error: {}\n", terminal_safe(e.what()));
        return 2;
    } catch (const error& e) {
        fmt::print(stderr, "kyvadlo: failed: {}\n", terminal_safe(e.what()));
        return 1;
    } catch (const std::bad_alloc&) {
        // Memory ran out (a limit such as ulimit -v, or a machine too small for the request):
        // a failure of this run, not a bug.
        fmt::print(stderr, "kyvadlo: failed: out of memory; a smaller request (size, dpi, duration, samples) or more memory\n");
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "kyvadlo: internal error: {}\n", terminal_safe(e.what()));
        return 1;
    }
    // What the commands printed sits in stdout's buffer: a write error shows only now.
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        fmt::print(stderr, "kyvadlo: failed: cannot write to standard output: {}\n", std::strerror(errno));
        return 1;
    }
    return exit_status;
}

void add_simulation_commands(CLI::App& app) {
    add_period_command(app);
    add_simulate_command(app);
    add_spectrum_command(app);
    add_stability_command(app);
}

void exec_beside(const char* name, char** argv) {
    block_interrupts_for_exec();
    char self[PATH_MAX] = {0};
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    std::string path = n > 0 ? std::string(self, std::size_t(n)) : std::string(argv[0]);
    path = path.substr(0, path.rfind('/') + 1) + name;
    ::execv(path.c_str(), argv);
    std::fprintf(stderr, "kyvadlo: internal error: cannot run %s: %s\n", path.c_str(), std::strerror(errno));
}

}  // namespace kyvadlo::cli
