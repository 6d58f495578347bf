// A model's trajectory at requested times, from the closed form or an integration, with an
// estimate of its error.
#pragma once

#include "sim/exact_simple.hpp"
#include "sim/integrate.hpp"
#include "sim/params.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace kyvadlo::sim {

struct trajectory {
    model m;
    std::vector<double> t;   // the requested times, s
    // {phi, dphi, gamma, dgamma}; gamma, dgamma are 0 for one pendulum; the driven model's
    // {phi, dphi, drive's work, damping's loss} (driven_rhs), the last two from 0 at t = 0.
    std::vector<state4> x;
    method used = method::exact;
    double tol = 0.0;        // tolerance of the adaptive method (0 for exact and fixed step)
    double step = 0.0;       // fixed step, s (0 for exact and adaptive)
    // Estimated largest absolute error of the angles (phi, and gamma for the double pendulum)
    // over all samples, rad.
    double error_estimate = 0.0;
    // The same for each component of the state on its own: {phi, dphi, gamma, dgamma} in rad and
    // rad/s (gamma's and dgamma's 0 for one pendulum), and for the energy of the samples
    // (energy(m, x): J for the double pendulum, J/(m l^2) otherwise). The rates' errors are not
    // the angles': with m2 >> m1 the lower arm's rate can be off 25 times as much.
    state4 component_error{};
    double energy_error = 0.0;
    // The part of error_estimate that comes from the inputs' rounding (input_rounding.hpp): what
    // the answer may move for starts and parameters within the last bit of those given.
    double input_error = 0.0;
    // The computation's own part (the angles'), as estimated before the inputs' was added.
    double computation_error = 0.0;
    std::string error_basis;  // how the estimates were obtained
    std::size_t rhs_evals = 0;  // right-hand-side evaluations, companion run included
    std::size_t steps = 0;      // accepted steps of the main run
};

// The largest rate (1/s: the start's, or the fall's 2 sqrt(g/l)) an integrated motion may have:
// its steps cannot go below 64 eps s. Faster starts and models are refused with a value_error.
inline constexpr double integrated_rate_max = 1e10;

// n equally spaced times over [0, t_end], both ends included (n >= 2).
std::vector<double> sample_times(double t_end, std::size_t n);

// The method `how` means for the model at tolerance `tol`: `automatic` is the closed form where
// there is one, else dop853 for the double pendulum; for the damped one rosenbrock4 where the
// damping is stiff for the tolerance (c >= 10 w max(1, (1e-8 / tol)^(1/4))), dopri5 where
// c >= 10 w short of that, and under lighter damping dop853 at 1e-9 and tighter and dopri5
// looser. Any other method is itself.
method resolved_method(const model& m, method how, double tol);

// Validates the model, the state and the options (value_error on a bad one) and computes the
// trajectory at `times` (ascending, >= 0). Integration failures throw numeric_error.
trajectory simulate(const model& m, const initial_state& s, std::span<const double> times,
                    const integrate_options& opt);

// The closed form of a model that has one (linear, linear-damped, simple) at `times`, into the
// first two elements of each of `out` (gamma's two set to 0 for the linear models).
void closed_form_fill(const model& m, const initial_state& s, std::span<const double> times, std::span<state4> out);

// The closed form of an undamped simple pendulum (m.kind == simple) at the next of its equally
// spaced `times`, from a sampler the caller keeps (exact_simple.hpp): what simulate gives with
// method::exact over all the times, a few at a time (an animation's chunks of frames), to within
// the harmonics that the sampler may leave out (its error estimate then their bound). Logged
// like simulate.
trajectory simulate_exact(const model& m, simple_exact_samples& samples, std::span<const double> times);
// The same states straight into `out` (an animation's chunk, 10 000 motions at a time): no
// trajectory made, timed or estimated, unless a sim_log is open (then through simulate_exact).
void sample_exact(const model& m, simple_exact_samples& samples, std::span<const double> times, std::span<state4> out);

// One integrated motion (any model; the method, as resolved_method gives it, one with dense
// output: dopri5, dop853 or rosenbrock4) whose states are asked for a piece of the times at a
// time, continuing from piece to piece (integrate.hpp's dense_run): what simulate gives over all the
// times at once, bit for bit. Validated like simulate; while a sim_log is open, a companion run
// at tol/32 estimates each piece's error and the piece is logged.
class dense_motion {
public:
    dense_motion(const model& m, const initial_state& s, const integrate_options& o);
    // `times`: ascending, >= 0, none before an earlier piece's last.
    void sample(std::span<const double> times, std::span<state4> out);

private:
    model m_;
    method how_;
    double tol_;
    dense_run run_;
    std::unique_ptr<dense_run> companion_;
};

// The fixed step used for rk4/symplectic when none is given: (T / 2 pi) tol^(1/4).
double default_fixed_step(const model& m, double tol);

}  // namespace kyvadlo::sim
