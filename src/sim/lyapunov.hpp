// The largest Lyapunov exponent of the double pendulum, two ways: two nearby trajectories
// with periodic renormalisation (Benettin et al. 1980), and the variational equations, whose
// tangent vector is carried exactly by forward-mode differentiation of the same equations.
#pragma once

#include "sim/params.hpp"

#include <string>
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

// A finite-time exponent of a chaotic orbit is one orbit's: after the predictability horizon
// the computed orbit is a nearby one, and the tolerance or a start moved by far less than any
// measurement would pick another with another finite-time exponent. The uncertainty is a
// standard uncertainty of that exponent, the larger of two estimates of its spread:
// - the largest difference from the main run of three companions, one at a second tolerance
//   (100 tol, or tol/100 where 100 tol passes 1e-3) and two from starts moved by `nudge` rad in
//   phi0 and in gamma0 at that tolerance (together about 1.2 times the main run's cost);
// - the standard error of the main run's time average from its batch means: the exponents of
//   `batches` equal stretches of the run, their standard deviation over sqrt(batches).
struct lyapunov_estimate {
    lyapunov_result main;
    double uncertainty = 0;          // 1/s
    std::vector<double> companions;  // their exponents, 1/s, in the order above
    double companion_spread = 0;     // the largest difference, 1/s
    double batch_error = 0;          // the batch means' standard error, 1/s (0 with < 2 batches)
    int batches = 0;
    double companion_tol = 0;
    double nudge = 1e-6;             // rad
    std::string basis;               // how the uncertainty was obtained, in words
};
double lyapunov_companion_tol(double tol);
lyapunov_estimate largest_lyapunov_with_uncertainty(const model& m, const initial_state& s, const lyapunov_options& o);

// The time over which an integration error `tol` grows to `display_limit` at the rate
// lambda: ln(display_limit / tol) / lambda; infinite for lambda <= 0.
double predictability_horizon(double lambda, double tol, double display_limit);

}  // namespace kyvadlo::sim
