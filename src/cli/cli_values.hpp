// Command-line values with units, and the model options shared by several subcommands.
#pragma once

#include "core/units.hpp"
#include "sim/params.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace kyvadlo::cli {

// Parses an option's text as a quantity; on failure (a NaN or an infinity included) throws
// value_error naming the option.
double parse_option(const std::string& option, const std::string& text, quantity q);

// A CLI11 check that a number lies in [lo, hi]; unlike CLI::Range it refuses NaN, which
// compares false with everything and would pass as no limit at all.
CLI::Validator in_range(double lo, double hi);
// The same for a count: a whole number, written 1000000 or 1e6, rewritten to its digits (use
// it with ->transform, so that the option's integer receives them).
CLI::Validator whole_in_range(double lo, double hi);

// The model parameters and initial state as typed on the command line.
struct model_options {
    std::string model = "simple";
    std::string l = "1", g = "9.8", c = "0";
    std::string m1 = "1", m2 = "1", l1 = "1", l2 = "1";
    std::string phi0 = "0", dphi0 = "0", gamma0 = "0", dgamma0 = "0";
    // The driven model's torque A cos(W t + psi), and whether the command takes that model.
    std::string drive = "0", omega_drive = "1", drive_phase = "0";
    bool driven_allowed = false;
};

void add_model_options(CLI::App& app, model_options& o, bool with_state);
// After add_model_options, for the commands that take the driven model: --drive,
// --omega-drive, --drive-phase, and `driven` among --model's values.
void add_drive_options(CLI::App& app, model_options& o);
sim::model to_model(const model_options& o);
sim::initial_state to_state(const model_options& o);

// The folder holding scenes/ and styles/: $KYVADLO_DATA, else PREFIX/share/kyvadlo beside an
// installed executable (PREFIX/bin), else the source tree it was built from.
std::filesystem::path data_dir();

// Writes text to the file (atomically) or, for an empty path or "-", to standard output.
void emit(const std::string& path, const std::string& text);

}  // namespace kyvadlo::cli
