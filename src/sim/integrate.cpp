#include "sim/integrate.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"

// GCC 12 reports odeint's stepper copies (inside make_controlled) as "maybe uninitialized":
// a false positive in Boost's headers, silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 on odeint's steppers
#endif
#include <boost/numeric/odeint.hpp>

#include "sim/dop853.hpp"
#include "sim/dopri5.hpp"
#include "sim/free_steps.hpp"
#include "sim/rosenbrock4.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace odeint = boost::numeric::odeint;

namespace {

// A method with dense output (dopri5, dop853, rosenbrock4): free steps, samples from the
// interpolant. The stepper may already have stepped (a continued run): samples inside its last
// step come from that step's interpolant. `store(i, state)` keeps sample i.
template <class Stepper, class Store>
void sample_dense(Stepper& stepper, double tol, std::span<const double> times, run_guard& guard, Store store) {
    std::size_t i = 0;
    while (true) {
        const double t_new = stepper.current_time();
        while (i < times.size() && times[i] <= t_new) {
            if (times[i] == t_new) {
                store(i, stepper.current_state());
            } else {
                typename Stepper::state x;
                stepper.calc_state(times[i], x);
                store(i, x);
            }
            ++i;
        }
        if (i == times.size()) return;
        guarded_step(stepper, tol, guard);
    }
}

// A run of a dense-output stepper over `times`, fresh or continued: a run not yet `started`
// gives x0 at the times <= 0 and starts at the first later one; the rest come from its steps.
// `store(i, state)` keeps sample i.
template <class Stepper, class Store>
void run_dense(Stepper& stepper, bool& started, const typename Stepper::state& x0, double tol,
               std::span<const double> times, run_guard& guard, Store store) {
    std::size_t i = 0;
    if (!started) {
        while (i < times.size() && times[i] <= 0.0) store(i++, x0);
        if (i == times.size()) return;
        stepper.initialize(x0, 0.0, first_step);
        started = true;
    }
    sample_dense(stepper, tol, times.subspan(i), guard, [&](std::size_t j, const auto& x) { store(i + j, x); });
}

template <template <std::size_t, class> class Stepper, class Sys, class State>
void drive_dense(Sys sys, double tol, const State& x0, std::span<const double> times, run_guard& guard,
                 std::vector<State>& out) {
    Stepper<std::tuple_size_v<State>, Sys> stepper(sys, tol);
    bool started = false;
    run_dense(stepper, started, x0, tol, times, guard, [&](std::size_t i, const State& x) { out[i] = x; });
}

// Adaptive stepper without dense output: free steps; a sample inside a step is computed from
// the step's start by `partial(stepper, sys, x, t, dt)`.
template <class Controlled, class Sys, class State, class Partial>
void drive_controlled(Controlled stepper, Sys sys, const State& x0, std::span<const double> times,
                      double dt0, run_guard& guard, std::vector<State>& out, Partial partial) {
    std::size_t i = 0;
    while (i < times.size() && times[i] <= 0.0) out[i++] = x0;
    State x = x0, trial{};
    double t = 0.0, dt = dt0;
    int fails = 0;
    while (i < times.size()) {
        double t_try = t;
        trial = x;
        if (stepper.try_step(sys, trial, t_try, dt) == odeint::fail) {
            if (++fails > 500)
                throw numeric_error(fmt::format(
                    "{}: 500 step-size reductions in a row at t = {} s (dt = {:g} s)",
                    to_string(guard.how), t, dt));
            guard.step_taken(t, dt);
            --guard.steps;  // a rejected step is no step
            continue;
        }
        fails = 0;
        guard.step_taken(t_try, t_try - t);
        guard.check(trial, t_try);
        while (i < times.size() && times[i] <= t_try) {
            if (times[i] == t_try) {
                out[i] = trial;
            } else {
                out[i] = x;
                partial(stepper, sys, out[i], t, times[i] - t);
            }
            ++i;
        }
        x = trial;
        t = t_try;
    }
}

// rkf78's partial step: one plain step of the 8th-order method.
struct one_plain_step {
    template <class Controlled, class Sys, class State>
    void operator()(Controlled& stepper, Sys& sys, State& x, double t, double dt) const {
        stepper.stepper().do_step(sys, x, t, dt);
    }
};

// Bulirsch-Stoer's partial step: a controlled sub-integration over [t, t + dt] with a copy of
// the stepper, so the sample has the tolerance's accuracy (odeint's bulirsch_stoer_dense_out
// interpolates far less accurately than its tolerance).
struct controlled_sub_run {
    template <class Controlled, class Sys, class State>
    void operator()(const Controlled& stepper, Sys& sys, State& x, double t, double dt) const {
        Controlled sub = stepper;
        const double t_end = t + dt;
        double h = dt;
        for (int n = 0; t < t_end; ++n) {
            if (n > 100000) throw numeric_error("bulirsch-stoer: a sample's sub-integration stalled");
            h = std::fmin(h, t_end - t);
            sub.try_step(sys, x, t, h);  // on success t advances, else h shrinks
        }
    }
};

// Fixed-step steppers: t_n = n h; a sample inside a step is one partial step from t_n.
template <class Stepper, class Sys, class State>
void drive_fixed(Stepper stepper, Sys sys, const State& x0, std::span<const double> times,
                 double h, run_guard& guard, std::vector<State>& out) {
    const double t_end = times.empty() ? 0.0 : times.back();
    const double n_needed = std::ceil(t_end / h);
    if (n_needed > double(guard.max_steps))
        throw numeric_error(fmt::format(
            "{}: step {:g} s over {} s needs {:.3g} steps, more than the limit {}; raise the "
            "limit (--max-steps) or take a larger step",
            to_string(guard.how), h, t_end, n_needed, guard.max_steps));
    std::size_t i = 0;
    State x = x0;
    double t = 0.0;
    for (std::size_t n = 0; i < times.size(); ++n) {
        while (i < times.size() && times[i] <= t) out[i++] = x;
        if (i == times.size()) break;
        const double t_next = double(n + 1) * h;
        // Samples strictly inside (t, t_next): partial steps from x.
        while (i < times.size() && times[i] < t_next) {
            out[i] = x;
            stepper.do_step(sys, out[i], t, times[i] - t);
            ++i;
        }
        stepper.do_step(sys, x, t, t_next - t);
        guard.step_taken(t_next, h);
        guard.check(x, t_next);
        t = t_next;
    }
}

// odeint's symplectic RKN steppers take (q, p) pairs and a force p' = f(q); this adapter
// presents them as steppers on the {phi, dphi} state.
template <class Force> struct symplectic_adapter {
    using coor = std::array<double, 1>;
    odeint::symplectic_rkn_sb3a_mclachlan<coor> stepper;
    Force force;
    template <class Sys> void do_step(Sys, state2& x, double t, double dt) {
        std::pair<coor, coor> qp{coor{x[0]}, coor{x[1]}};
        stepper.do_step(force, qp, t, dt);
        x = {qp.first[0], qp.second[0]};
    }
};

struct linear_force {
    double w2;
    rhs_counter counter;
    void operator()(const std::array<double, 1>& q, std::array<double, 1>& dp) const {
        counter.tick();
        dp[0] = -w2 * q[0];
    }
};
struct pendulum_force {
    double w2;
    rhs_counter counter;
    void operator()(const std::array<double, 1>& q, std::array<double, 1>& dp) const {
        counter.tick();
        dp[0] = -w2 * std::sin(q[0]);
    }
};

template <class State, class Sys, class MakeForce>
run_result<State> integrate_any(Sys sys, const State& x0, std::span<const double> times,
                                method how, double tol, double step, std::size_t max_steps,
                                MakeForce make_force) {
    run_result<State> res;
    res.x.resize(times.size());
    sys.count = &res.rhs_evals;
    run_guard guard{how, max_steps};
    const double dt0 = first_step;
    try {
        switch (how) {
        case method::dopri5:
            drive_dense<dopri5_dense>(sys, tol, x0, times, guard, res.x);
            break;
        case method::dop853:
            drive_dense<dop853_dense>(sys, tol, x0, times, guard, res.x);
            break;
        case method::rosenbrock4:
            if constexpr (std::is_same_v<State, state2> && requires(const Sys& f, const State& x) { f.jacobian(x); }) {
                drive_dense<rosenbrock4_dense>(sys, tol, x0, times, guard, res.x);
                break;
            } else {
                throw std::logic_error("integrate: rosenbrock4 for the double or driven pendulum (require_applicable refuses it)");
            }
        case method::bulirsch_stoer:
            drive_controlled(odeint::bulirsch_stoer<State>(tol, 0.0), sys, x0, times, dt0, guard,
                             res.x, controlled_sub_run{});
            break;
        case method::rkf78:
            drive_controlled(odeint::make_controlled(tol, 0.0,
                                                     odeint::runge_kutta_fehlberg78<State>()),
                             sys, x0, times, dt0, guard, res.x, one_plain_step{});
            break;
        case method::rk4:
            drive_fixed(odeint::runge_kutta4<State>(), sys, x0, times, step, guard, res.x);
            break;
        case method::symplectic:
            if constexpr (std::is_same_v<State, state2> && !std::is_same_v<decltype(make_force(nullptr)), int>) {
                auto adapter = make_force(&res.rhs_evals);
                drive_fixed(adapter, sys, x0, times, step, guard, res.x);
                break;
            } else {
                throw std::logic_error("integrate: symplectic for the double or driven pendulum (require_applicable refuses it)");
            }
        case method::automatic:
        case method::exact:
            throw usage_error(fmt::format("integrate: '{}' is not an integration method",
                                          to_string(how)));
        }
    } catch (const odeint::odeint_error& e) {
        throw numeric_error(fmt::format("{} at tolerance {:g}: {}", to_string(how), tol, e.what()));
    }
    res.steps = guard.steps;
    return res;
}

struct no_force {
    int operator()(std::size_t*) const { return 0; }
};

}  // namespace

run_result<state2> integrate(const linear_rhs& sys, const state2& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps) {
    require_applicable(how, {false, sys.c != 0.0, true});
    auto make_force = [&](std::size_t* count) {
        return symplectic_adapter<linear_force>{{}, linear_force{sys.w2, rhs_counter{count}}};
    };
    return integrate_any(sys, x0, times, how, tol, step, max_steps, make_force);
}

run_result<state2> integrate(const pendulum_rhs& sys, const state2& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps) {
    require_applicable(how, {false, sys.c != 0.0, sys.c == 0.0});
    auto make_force = [&](std::size_t* count) {
        return symplectic_adapter<pendulum_force>{{}, pendulum_force{sys.w2, rhs_counter{count}}};
    };
    return integrate_any(sys, x0, times, how, tol, step, max_steps, make_force);
}

run_result<state2> integrate(const driven_rhs& sys, const state2& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps) {
    require_applicable_driven(how, {false, sys.c != 0.0, false});
    return integrate_any(sys, x0, times, how, tol, step, max_steps, no_force{});
}

run_result<state4> integrate(const driven_rhs& sys, const state4& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps) {
    require_applicable_driven(how, {false, sys.c != 0.0, false});
    return integrate_any(sys, x0, times, how, tol, step, max_steps, no_force{});
}

run_result<state4> integrate(const double_rhs& sys, const state4& x0,
                             std::span<const double> times, method how, double tol, double step,
                             std::size_t max_steps) {
    require_applicable(how, {true, false, false});
    return integrate_any(sys, x0, times, how, tol, step, max_steps, no_force{});
}

// The state a continued run keeps: its guard, its count and where it starts; the stepper (sized
// for its method and model: a phase flow keeps 10 000 of them) is the derived class's.
struct dense_run::impl {
    impl(method how, const state4& x, double t, std::size_t max_steps) : tol(t), guard{how, max_steps}, x0(x) {}
    virtual ~impl() = default;
    virtual void sample(std::span<const double> times, std::span<state4> out) = 0;
    double tol;
    run_guard guard;
    std::size_t evals = 0;
    state4 x0;
    bool started = false;
};

namespace {

template <class Sys> Sys counted(Sys sys, std::size_t* n) {
    sys.count = n;
    return sys;
}

template <class Stepper> struct dense_impl final : dense_run::impl {
    Stepper stepper;
    template <class Sys>
    dense_impl(method how, Sys sys, const state4& x, double t, std::size_t max_steps)
        : impl(how, x, t, max_steps), stepper(counted(std::move(sys), &evals), t) {}

    void sample(std::span<const double> times, std::span<state4> out) override {
        using state = typename Stepper::state;
        constexpr std::size_t n = std::tuple_size_v<state>;
        state x{};
        std::copy_n(x0.begin(), n, x.begin());
        run_dense(stepper, started, x, tol, times, guard, [&](std::size_t i, const state& s) {
            state4 y{};
            std::copy_n(s.begin(), n, y.begin());
            out[i] = y;
        });
    }
};

template <template <std::size_t, class> class Stepper>
std::unique_ptr<dense_run::impl> make_dense_single(method how, const model& m, const state4& x0, double tol, std::size_t max_steps) {
    if (m.kind == model_kind::linear || m.kind == model_kind::linear_damped)
        return std::make_unique<dense_impl<Stepper<2, linear_rhs>>>(how, make_linear_rhs(m), x0, tol, max_steps);
    return std::make_unique<dense_impl<Stepper<2, pendulum_rhs>>>(how, make_pendulum_rhs(m), x0, tol, max_steps);
}

template <template <std::size_t, class> class Stepper>
std::unique_ptr<dense_run::impl> make_dense(method how, const model& m, const state4& x0, double tol, std::size_t max_steps) {
    // The driven model's four components: phi, dphi, the drive's work and the damping's loss.
    if (m.is_driven()) return std::make_unique<dense_impl<Stepper<4, driven_rhs>>>(how, make_driven_rhs(m), x0, tol, max_steps);
    if (!m.is_double()) return make_dense_single<Stepper>(how, m, x0, tol, max_steps);
    return std::make_unique<dense_impl<Stepper<4, double_rhs>>>(how, make_double_rhs(m), x0, tol, max_steps);
}

}  // namespace

dense_run::dense_run(const model& m, method how, const state4& x0, double tol, std::size_t max_steps) {
    switch (how) {
    case method::dopri5: p_ = make_dense<dopri5_dense>(how, m, x0, tol, max_steps); break;
    case method::dop853: p_ = make_dense<dop853_dense>(how, m, x0, tol, max_steps); break;
    case method::rosenbrock4:
        if (m.is_double() || m.is_driven()) throw std::logic_error("dense_run: rosenbrock4 is for the autonomous single pendulum");
        p_ = make_dense_single<rosenbrock4_dense>(how, m, x0, tol, max_steps);
        break;
    default:
        throw std::logic_error(fmt::format("dense_run: {} has no dense output; dopri5, dop853 or rosenbrock4", to_string(how)));
    }
}
dense_run::~dense_run() = default;
dense_run::dense_run(dense_run&&) noexcept = default;
dense_run& dense_run::operator=(dense_run&&) noexcept = default;
std::size_t dense_run::rhs_evals() const { return p_->evals; }
std::size_t dense_run::steps() const { return p_->guard.steps; }
void dense_run::sample(std::span<const double> times, std::span<state4> out) { p_->sample(times, out); }

}  // namespace kyvadlo::sim

namespace kyvadlo::sim {

namespace {

template <std::size_t N, class Sys>
std::vector<state4> reference_run(Sys sys, const state4& x0, std::span<const double> times, long double tol) {
    using lstate = std::array<long double, N>;
    using stepper_t = odeint::runge_kutta_fehlberg78<lstate, long double, lstate, double>;
    lstate y0{};
    for (std::size_t i = 0; i < N; ++i) y0[i] = x0[i];
    std::vector<lstate> out(times.size());
    run_guard guard{method::rkf78, 1'000'000'000};
    drive_controlled(odeint::make_controlled(tol, tol, stepper_t()), sys, y0, times, 1e-4,
                     guard, out, one_plain_step{});
    std::vector<state4> r(times.size());
    for (std::size_t k = 0; k < times.size(); ++k)
        for (std::size_t i = 0; i < N; ++i) r[k][i] = double(out[k][i]);
    return r;
}

}  // namespace

std::vector<state4> integrate_reference(const model& m, const state4& x0,
                                        std::span<const double> times, long double tol) {
    switch (m.kind) {
    case model_kind::linear:
    case model_kind::linear_damped: return reference_run<2>(make_linear_rhs(m), x0, times, tol);
    case model_kind::simple:
    case model_kind::damped: return reference_run<2>(make_pendulum_rhs(m), x0, times, tol);
    case model_kind::double_pendulum: return reference_run<4>(make_double_rhs(m), x0, times, tol);
    case model_kind::driven:
    case model_kind::linear_driven: return reference_run<4>(make_driven_rhs(m), x0, times, tol);
    }
    return {};
}

}  // namespace kyvadlo::sim
