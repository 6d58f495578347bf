// Small-amplitude normal modes of the double pendulum: M q'' + K q = 0 with
// M = [[(m1+m2) l1^2, m2 l1 l2], [m2 l1 l2, m2 l2^2]], K = diag((m1+m2) g l1, m2 g l2),
// solved exactly as the 2x2 generalised eigenproblem K v = W^2 M v.
#pragma once

#include "sim/params.hpp"

#include <array>

namespace kyvadlo::sim {

struct normal_mode {
    double omega = 0.0;   // angular frequency W, 1/s
    double period = 0.0;  // 2 pi / W, s
    double shape = 0.0;   // gamma amplitude per unit phi amplitude (> 0 in phase, < 0 anti-phase)
};

struct double_modes {
    normal_mode in_phase;    // the slower mode
    normal_mode anti_phase;  // the faster mode
    // The thesis's approximations (Sec. 5.3, after Pook), for comparison:
    double t1_pook = 0.0;  // T1 = 2 pi sqrt((l1 + l2)/g), in-phase
    double t2_pook = 0.0;  // T2 = pi sqrt(m1 (l1 + l2) / (m2 g)), anti-phase
};

double_modes normal_modes(const model& m);

// The roots W^2 of det(K - W^2 M) = 0 for the double pendulum at rest with cos phi = cos_phi and
// cos gamma = cos_gamma (each +1 or -1: the four equilibria), where K is the potential's Hessian
// there; ascending. A negative root is an unstable direction. Each to a few ulp: the
// discriminant is a sum of squares and the small root is the product over the large one.
std::array<double, 2> rest_mode_roots(const model& m, double cos_phi, double cos_gamma);

}  // namespace kyvadlo::sim
