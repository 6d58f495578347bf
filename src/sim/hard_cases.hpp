// The hard cases of kyvadlo's numbers, each against an independent reference: the closed form
// near the separatrix (stored 80-digit references), stiff damping with every adaptive method,
// a long symplectic run, extreme lengths, the inverted start and the chaotic double pendulum
// (a long-double rkf78 run or the closed form as the reference). For `kyvadlo bench hard-cases`.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kyvadlo::sim {

struct hard_case_row {
    std::string name;      // what was computed
    double value = 0;      // phi at the sample where it is furthest from the reference, rad
    double reference = 0;  // the reference there
    double error = 0;      // the largest |phi - reference| over the samples
    double estimate = 0;   // the error estimate reported with the result
    double computation = 0;  // its part that is the computation's own (the rest is the inputs')
    double ratio() const { return estimate > 0 ? error / estimate : 0.0; }
    // Honest: the true error within 1.5 times the estimate, or below 1e-12 rad.
    bool honest() const { return error <= 1e-12 || error <= 1.5 * estimate; }
};

// Every case; `data` is the folder of closed_form_hard.csv (tests/sim/data in the source tree).
// Throws std::runtime_error where the file cannot be read.
std::vector<hard_case_row> run_hard_cases(const std::filesystem::path& data);

}  // namespace kyvadlo::sim
