// Integration of a model's equations with a named method (Boost.Odeint's steppers, and for dopri5
// kyvadlo's own with odeint's steps, sim/dopri5.hpp), sampled at exactly the requested times.
//
// Sampling never steps at the sampling rate and never interpolates linearly:
// - dopri5 takes free adaptive steps and evaluates its dense output (a 4th-order interpolant;
//   sim/dopri5.hpp: odeint's steps, a cheaper evaluation);
// - dop853 takes free adaptive steps and evaluates its 7th-order dense output (sim/dop853.hpp;
//   three more evaluations in a step that holds samples);
// - rosenbrock4 (single pendulum) takes free adaptive steps, linearly implicit with the exact
//   Jacobian, and evaluates its 3rd-order dense output (sim/rosenbrock4.hpp);
// - rkf78 takes free adaptive steps; a sample inside a step is computed by one extra rkf78 step
//   of the partial length from the step's start (8th order, smaller than the step itself);
// - bulirsch-stoer takes free adaptive steps; a sample inside a step is a controlled
//   sub-integration from the step's start (odeint's bulirsch_stoer_dense_out interpolant is
//   far less accurate than its tolerance, so it is not used);
// - rk4 and symplectic take fixed steps t_n = n h; a sample is one partial step from t_n.
#pragma once

#include "sim/models.hpp"

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::sim {

enum class method {
    automatic,       // the closed form where one exists, else dop853, rosenbrock4 or dopri5 (resolved_method)
    exact,           // the closed form (linear, linear-damped, simple)
    dopri5,          // Dormand-Prince 5(4), adaptive, dense output
    dop853,          // Dormand-Prince 8(5,3), adaptive, dense output of order 7
    rosenbrock4,     // Rosenbrock 4(3), linearly implicit, for stiff damping; single pendulum
    rkf78,           // Runge-Kutta-Fehlberg 7(8), adaptive
    bulirsch_stoer,  // Bulirsch-Stoer extrapolation, adaptive, any time by sub-integration
    symplectic,      // McLachlan's symmetric 4th-order RKN (odeint symplectic_rkn_sb3a_mclachlan), fixed step
    rk4              // classical Runge-Kutta, fixed step
};

std::string_view to_string(method m);
std::optional<method> parse_method(std::string_view name);
std::string method_names();  // "auto, exact, dopri5, ...": every name parse_method takes
// Nominal order of convergence of a method's global error (0 for exact/automatic).
int nominal_order(method m);
bool is_fixed_step(method m);
bool has_dense_output(method m);  // dopri5, dop853, rosenbrock4

// What a method is asked to integrate, for require_applicable.
struct method_target {
    bool double_pendulum = false;
    bool damped = false;       // c > 0
    bool closed_form = false;  // the model has one (method::exact)
};
// Throws value_error("method", ...) listing the methods that apply when `how` does not.
void require_applicable(method how, const method_target& t);
// The same for an equation that depends on t (the driven model): only the methods whose
// table entry takes a non-autonomous equation.
void require_applicable_driven(method how, const method_target& t);

struct integrate_options {
    method how = method::automatic;
    // Local error tolerance per step of the adaptive methods, absolute, in the state's units
    // (rad, rad/s). Absolute, not relative: an angle that has turned over many times must not
    // lose accuracy because it has grown. The global error it leads to is estimated and
    // reported (trajectory::error_estimate); near the separatrix or in chaos it is far larger.
    double tol = 1e-10;
    double step = 0.0;       // fixed step of rk4 and symplectic, s; 0: h = (T/2pi) tol^(1/4)
    bool estimate_error = true;  // run a companion integration to estimate the global error
    // 2: that companion (or the half-step run of a fixed-step method) runs on a thread of its
    // own beside the main integration; the same results as 1, which runs one after the other.
    int threads = 1;
    std::size_t max_steps = 100'000'000;  // an integration needing more steps is refused
};

// The raw result of one integration run: states at the requested times and its cost.
template <class State> struct run_result {
    std::vector<State> x;
    std::size_t rhs_evals = 0;
    std::size_t steps = 0;
};

// Integrates sys from x0 at t = 0 and returns the states at `times` (ascending, >= 0).
// Throws numeric_error on step-size underflow, a non-finite state or too many steps.
// For method::symplectic the system must be a single-pendulum model without damping.
run_result<state2> integrate(const linear_rhs& sys, const state2& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps);
run_result<state2> integrate(const pendulum_rhs& sys, const state2& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps);
// The driven model: {phi, dphi} alone, or with the drive's work and the damping's loss
// ({phi, dphi, W_d, D}, driven_rhs).
run_result<state2> integrate(const driven_rhs& sys, const state2& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps);
run_result<state4> integrate(const driven_rhs& sys, const state4& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps);
run_result<state4> integrate(const double_rhs& sys, const state4& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps);

}  // namespace kyvadlo::sim

namespace kyvadlo::sim {

// One motion integrated by a method with dense output (dopri5, dop853, rosenbrock4) a piece at
// a time: each call to `sample` carries on from where the last one stopped (steps, step size,
// interpolant), so that many calls over consecutive pieces of the times give what one
// integration over all of them gives (the same steps; tested). For an animation's chunks of
// frames, where starting afresh at every chunk cost more than the integration itself.
// Single-pendulum states use elements 0 and 1 (2 and 3 are 0).
class dense_run {
public:
    // Throws logic_error for a method without dense output.
    dense_run(const model& m, method how, const state4& x0, double tol, std::size_t max_steps);
    ~dense_run();
    dense_run(dense_run&&) noexcept;
    dense_run& operator=(dense_run&&) noexcept;
    // The states at `times`: ascending, >= 0, none before the last time of an earlier call.
    // Throws numeric_error like integrate.
    void sample(std::span<const double> times, std::span<state4> out);
    std::size_t rhs_evals() const;
    std::size_t steps() const;

    struct impl;

private:
    std::unique_ptr<impl> p_;
};

// An independent high-precision reference: rkf78 in long double (64-bit mantissa) at
// tolerance 1e-17 (or `tol`), with the same partial-step sampling. Slow; for tests and benchmarks.
// The state is returned rounded to double; single-pendulum states use elements 0 and 1.
std::vector<state4> integrate_reference(const model& m, const state4& x0,
                                        std::span<const double> times, long double tol = 1e-17L);

}  // namespace kyvadlo::sim
