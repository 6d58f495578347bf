// Free steps of a dense-output method (dopri5 or dop853) on any system, for the computations that
// look inside each step (crossings, flips, Poincaré sections) or change their state between
// intervals (the Lyapunov exponent's renormalisation). Every step passes the run_guard that
// integrate's drivers use, so these share integrate's meaning of the tolerance (absolute, per
// step), its step limit and its checks for NaN, step-size underflow and Ctrl-C.
#pragma once

#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "sim/dop853.hpp"
#include "sim/dopri5.hpp"
#include "sim/integrate.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include <fmt/format.h>

namespace kyvadlo::sim {

// The first step every adaptive driver tries, s (the controllers adjust it from there).
inline constexpr double first_step = 1e-3;

// Guards shared by every driver: step count, step-size underflow, non-finite states, and a look
// at SIGINT/SIGTERM every 65 536 steps (a fraction of a millisecond at most).
struct run_guard {
    method how;
    std::size_t max_steps;
    std::size_t steps = 0;

    void step_taken(double t, double dt) {
        if ((steps & 0xFFFF) == 0) throw_if_interrupted();
        if (++steps > max_steps)
            throw numeric_error(fmt::format(
                "{}: more than {} steps needed to reach t = {} s; raise the limit (--max-steps) "
                "or loosen the tolerance",
                to_string(how), max_steps, t));
        if (!(std::fabs(dt) > 64.0 * std::numeric_limits<double>::epsilon() * std::fmax(1.0, std::fabs(t))))
            throw numeric_error(fmt::format(
                "{}: step size underflow (dt = {:g} s) at t = {} s: the equations are too stiff "
                "or singular there for this method",
                to_string(how), dt, t));
    }
    template <class State> void check(const State& x, double t) const {
        for (const auto v : x)
            if (!std::isfinite(v))
                throw numeric_error(fmt::format("{}: the state became NaN or infinite at t = {} s", to_string(how), t));
    }
};

// One accepted step of `stepper` through `guard`.
template <class Stepper> void guarded_step(Stepper& stepper, double tol, run_guard& guard) {
    if (!stepper.do_step())
        throw numeric_error(fmt::format("{} at tolerance {:g}: 500 step-size reductions in a row at t = {} s (dt = {:g} s)",
                                        to_string(guard.how), tol, stepper.current_time(), stepper.current_time_step()));
    guard.step_taken(stepper.current_time(), stepper.current_time() - stepper.previous_time());
    guard.check(stepper.current_state(), stepper.current_time());
}

template <class Stepper> class free_steps {
public:
    using state = typename Stepper::state;

    free_steps(Stepper stepper, method how, double tol, std::size_t max_steps)
        : stepper_(std::move(stepper)), tol_(tol), guard_{how, max_steps} {}

    // (Re)starts at x0, t0 with a first try of dt0 (a restart keeps the step count).
    void start(const state& x0, double t0, double dt0 = first_step) { stepper_.initialize(x0, t0, dt0); }
    // One accepted step, from previous_time() to time().
    void step() { guarded_step(stepper_, tol_, guard_); }
    double time() const { return stepper_.current_time(); }
    double previous_time() const { return stepper_.previous_time(); }
    double step_size() const { return stepper_.current_time_step(); }
    const state& current() const { return stepper_.current_state(); }
    // The state at t within the last step, from the method's dense output.
    state at(double t) {
        if (t == stepper_.current_time()) return stepper_.current_state();
        state x;
        stepper_.calc_state(t, x);
        return x;
    }
    // Steps until t_end lies within the last step; the state there.
    state advance_to(double t_end) {
        while (stepper_.current_time() < t_end) step();
        return at(t_end);
    }
    std::size_t steps() const { return guard_.steps; }

private:
    Stepper stepper_;
    double tol_;
    run_guard guard_;
};

// The dense-output explicit method a search uses, as `auto` picks among them: dop853 for the
// double pendulum, for one pendulum dop853 at 1e-9 and tighter and dopri5 looser.
inline method search_method(const model& m, double tol) {
    return m.is_double() || tol <= 1e-9 ? method::dop853 : method::dopri5;
}

// Calls f(steps) with free_steps of `how` (dopri5 or dop853) on `sys`, whose state has N
// elements; returns what f returns.
template <std::size_t N, class Sys, class F>
decltype(auto) with_free_steps(method how, Sys sys, double tol, std::size_t max_steps, F&& f) {
    if (how == method::dop853) {
        free_steps<dop853_dense<N, Sys>> s(dop853_dense<N, Sys>(std::move(sys), tol), how, tol, max_steps);
        return f(s);
    }
    if (how != method::dopri5) throw std::logic_error("with_free_steps: dopri5 or dop853");
    free_steps<dopri5_dense<N, Sys>> s(dopri5_dense<N, Sys>(std::move(sys), tol), how, tol, max_steps);
    return f(s);
}

}  // namespace kyvadlo::sim
