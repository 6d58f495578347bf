// kyvadlo bench hard-cases: kyvadlo's numbers on the hardest cases against independent
// references, with each result's true error, its reported estimate and their ratio.
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "sim/hard_cases.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

struct hard_cases_args {
    std::string data = "tests/sim/data";  // as in the source tree
    bool check = false;
};

void run_hard_cases(const hard_cases_args& a) {
    std::vector<sim::hard_case_row> rows;
    try {
        rows = sim::run_hard_cases(a.data);
    } catch (const std::runtime_error& e) {
        throw usage_error(fmt::format("{} (--data names the folder of the stored references)", e.what()));
    }
    std::string text =
        "| case | phi | reference | true error | estimate | of it the computation's | true / estimate |\n|---|---|---|---|---|---|---|\n";
    std::size_t dishonest = 0;
    for (const auto& r : rows) {
        text += fmt::format("| {} | {:.17g} | {:.17g} | {:.3g} | {:.3g} | {:.3g} | {:.3g}{} |\n", r.name, r.value, r.reference,
                            r.error, r.estimate, r.computation, r.ratio(), r.honest() ? "" : " **over 1.5**");
        if (!r.honest()) ++dishonest;
    }
    text += fmt::format("\n{} cases; {} with a true error above 1e-12 rad and over 1.5 times its estimate.\n", rows.size(), dishonest);
    std::fputs(text.c_str(), stdout);
    if (a.check && dishonest > 0) throw numeric_error(fmt::format("{} estimates below their true error (see the table)", dishonest));
}

}  // namespace

void add_hard_cases_bench(CLI::App& bench) {
    auto a = std::make_shared<hard_cases_args>();
    auto* cmd = bench.add_subcommand("hard-cases",
                                     "The hardest cases (near the separatrix, stiff damping, 1e5 periods, extreme lengths, "
                                     "the inverted start, chaos) against independent references: true error, estimate, "
                                     "their ratio (Markdown table)");
    cmd->add_option("--data", a->data, "The folder of the stored references (closed_form_hard.csv; tests/sim/data of the source tree)")->capture_default_str();
    cmd->add_flag("--check", a->check, "Exit with status 1 if an estimate is below its true error (true error > 1e-12 rad and > 1.5x)");
    cmd->callback([a] { run_hard_cases(*a); });
}

}  // namespace kyvadlo::cli
