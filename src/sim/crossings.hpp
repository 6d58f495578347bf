// Periods measured on a trajectory: upward crossings of a level by one state component,
// located on a dense output (dopri5 or dop853, sim/free_steps.hpp) and refined by a bracketing
// root finder (TOMS 748).
#pragma once

#include "sim/params.hpp"

#include <vector>

namespace kyvadlo::sim {

// Times in (0, t_end] where state component `index` (0 phi, 1 dphi, 2 gamma, 3 dgamma)
// crosses `level` from below. The crossing times are refined to about 1e-13 s; the
// trajectory itself is accurate to `tol`.
std::vector<double> upward_crossings(const model& m, const initial_state& s, double t_end,
                                     int index, double level = 0.0, double tol = 1e-12);

// Mean spacing of successive crossings (the period, or the damped quasi-period); NaN when
// fewer than two crossings were found.
double mean_spacing(const std::vector<double>& crossings);

}  // namespace kyvadlo::sim
