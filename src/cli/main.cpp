// kyvadlo: an offline renderer of pendulum dynamics. The command line is a thin layer over
// the stage libraries; errors in what the user asked for exit with status 2, failures of a
// computation with status 1.
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include <fmt/format.h>

int main(int argc, char** argv) {
    CLI::App app{"kyvadlo: pendulum dynamics, exact where an exact answer exists"};
    app.require_subcommand(1);
    kyvadlo::cli::add_period_command(app);
    kyvadlo::cli::add_simulate_command(app);
    kyvadlo::cli::add_stability_command(app);
    kyvadlo::cli::add_bench_command(app);
    kyvadlo::cli::add_render_commands(app);
    kyvadlo::cli::add_compare_command(app);
    kyvadlo::cli::add_chaos_commands(app);
    kyvadlo::install_interrupt_handlers();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
        fmt::print(stderr, "kyvadlo: error: {} (see kyvadlo --help)\n", e.what());
        return 2;
    } catch (const kyvadlo::interrupted& e) {
        fmt::print(stderr, "kyvadlo: {}\n", e.what());
        return 130;
    } catch (const kyvadlo::value_error& e) {
        const std::string& n = e.name();
        fmt::print(stderr, "kyvadlo: error: {}{} {}: allowed: {}\n", n.starts_with("-") ? "" : "--",
                   n, e.value(), e.allowed());
        return 2;
    } catch (const kyvadlo::usage_error& e) {
        fmt::print(stderr, "kyvadlo: error: {}\n", e.what());
        return 2;
    } catch (const kyvadlo::error& e) {
        fmt::print(stderr, "kyvadlo: failed: {}\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "kyvadlo: internal error: {}\n", e.what());
        return 1;
    }
    return kyvadlo::cli::exit_status;
}
