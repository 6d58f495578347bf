#include "cli/warnings.hpp"

#include "cli/commands.hpp"
#include "core/quote.hpp"

#include <atomic>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {
std::atomic<std::size_t> printed{0};
}  // namespace

void print_warning(const std::string& w) {
    fmt::print(stderr, "kyvadlo: warning: {}\n", terminal_safe(w));
    ++printed;
}

void finish_strict(bool strict) {
    if (!strict || printed == 0) return;
    fmt::print(stderr, "kyvadlo: --strict: {} warning{}, so exit status 1\n", printed.load(), printed == 1 ? "" : "s");
    if (exit_status == 0) exit_status = 1;
}

}  // namespace kyvadlo::cli
