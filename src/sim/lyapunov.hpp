// The largest Lyapunov exponent of the double pendulum, two ways: two nearby trajectories
// with periodic renormalisation (Benettin et al. 1980), and the variational equations, whose
// tangent vector is carried exactly by forward-mode differentiation of the same equations.
#pragma once

#include "sim/params.hpp"

#include <vector>

namespace kyvadlo::sim {

enum class lyapunov_method { two_trajectories, variational };

struct lyapunov_result {
    double lambda_max = 0;             // 1/s, the running estimate at t_end
    std::vector<double> t;             // renormalisation times, s
    std::vector<double> running;       // the running estimate at each, 1/s (its convergence)
    double tol = 0;                    // integration tolerance used
};

struct lyapunov_options {
    lyapunov_method how = lyapunov_method::variational;
    double t_end = 100;        // s
    double renormalise = 0.5;  // s between renormalisations
    double d0 = 1e-8;          // initial separation (two trajectories), in state units
    double tol = 1e-10;        // local error tolerance per step, absolute (dop853)
};

// The most renormalisation intervals a run may have (each keeps two doubles of convergence).
inline constexpr double max_renormalisations = 1e7;

lyapunov_result largest_lyapunov(const model& m, const initial_state& s, const lyapunov_options& o);

// The time over which an integration error `tol` grows to `display_limit` at the rate
// lambda: ln(display_limit / tol) / lambda; infinite for lambda <= 0.
double predictability_horizon(double lambda, double tol, double display_limit);

}  // namespace kyvadlo::sim
