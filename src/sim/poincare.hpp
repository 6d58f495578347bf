// Poincare sections of the double pendulum: the points (gamma, gamma') where the motion crosses
// phi = 0 with phi' > 0, located on dense output.
#pragma once

#include "sim/params.hpp"

#include <array>
#include <vector>

namespace kyvadlo::sim {

// A start on the section at energy E (J): phi = 0, gamma = gamma0, gamma' = 0 and phi' > 0 from
// E = T + V. False when gamma0 is not reachable at that energy.
bool section_start(const model& m, double energy, double gamma0, initial_state& out);

// Section points (gamma wrapped to (-pi, pi], gamma') over (0, t_end].
std::vector<std::array<double, 2>> poincare_section(const model& m, const initial_state& s, double t_end, double tol);

}  // namespace kyvadlo::sim
