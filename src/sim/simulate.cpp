#include "sim/simulate.hpp"

#include "sim/sim_log.hpp"

#include "core/error.hpp"
#include "sim/exact_linear.hpp"
#include "sim/exact_simple.hpp"
#include "sim/input_rounding.hpp"
#include "sim/linear_driven.hpp"
#include "sim/models.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <cmath>
#include <exception>
#include <future>
#include <optional>
#include <limits>
#include <type_traits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::sim {

std::vector<double> sample_times(double t_end, std::size_t n) {
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = t_end * double(i) / double(n - 1);
    if (n > 0) t.back() = t_end;
    return t;
}

double default_fixed_step(const model& m, double tol) {
    return m.time_scale() / (2.0 * std::numbers::pi) * std::pow(tol, 0.25);
}

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

void validate_options(const model& m, const integrate_options& o, std::span<const double> times, const initial_state& s = {}) {
    if (m.is_driven())
        require_applicable_driven(o.how, {false, m.c > 0.0, m.has_closed_form()});
    else
        require_applicable(o.how, {m.is_double(), m.c > 0.0, m.has_closed_form()});
    if (!(std::isfinite(o.tol) && o.tol >= 1e-15 && o.tol <= 1e-1))
        throw value_error("tol", fmt::format("{}", o.tol), "a tolerance in [1e-15, 0.1]");
    if (!(std::isfinite(o.step) && o.step >= 0.0))
        throw value_error("step", fmt::format("{}", o.step), "a step > 0 s (or 0 for automatic)");
    if (o.max_steps < 1)
        throw value_error("max-steps", fmt::format("{}", o.max_steps), "an integer >= 1");
    // One pass without a branch a time (a comparison pair each: NaN and inf fail them), and only
    // on failure a second one to say which time is wrong. The first time is compared with 0.
    auto good_after = [](double prev, double t) { return (t >= prev) & (t <= std::numeric_limits<double>::max()); };
    unsigned bad = 0;
    double prev = 0.0;
    for (const double t : times) {
        bad |= static_cast<unsigned>(!good_after(prev, t));
        prev = t;
    }
    if (bad == 0) {
        // The phase (rate t) is known to a relative eps at best: past 1e12 rad, 1e-4 rad of it.
        const double rate = std::fmax(2.0 * std::numbers::pi / m.time_scale(), std::fmax(std::fabs(s.dphi0), std::fabs(s.dgamma0)));
        if (!times.empty() && times.back() * rate > 1e12)
            throw value_error("t-end", fmt::format("{}", times.back()),
                              fmt::format("a time up to {:.3g} s for this model and start: the motion's phase (its rate "
                                          "{:.3g} rad/s times t) must stay below 1e12 rad, or more than 1e-4 rad of it is "
                                          "rounding",
                                          1e12 / rate, rate));
        return;
    }
    prev = 0.0;
    for (const double t : times) {
        if (!good_after(prev, t)) throw value_error("times", fmt::format("{}", t), "finite, ascending times >= 0 s");
        prev = t;
    }
}

// The integrators' steps are at least 64 eps s (run_guard's step-size floor, absolute in
// seconds): a motion faster than integrated_rate_max cannot be resolved by them and would end in
// a step-size underflow. Refused before the run, naming the start's rate or g, whichever is the
// faster (the closed forms have no such limit).
void require_resolvable_rates(const model& m, const initial_state& s) {
    const double fall = m.is_double() ? 2.0 * std::sqrt(m.g / std::fmin(m.l1, m.l2)) : 2.0 * m.omega();
    const double start = std::fmax(std::fabs(s.dphi0), std::fabs(s.dgamma0));
    if (std::fmax(fall, start) <= integrated_rate_max) return;
    const std::string why = fmt::format("an integrator's steps, at least {:.2g} s, cannot follow faster motion; "
                                        "the closed form (method exact) can, where the model has one",
                                        64.0 * eps);
    if (start >= fall)
        throw value_error(std::fabs(s.dphi0) >= std::fabs(s.dgamma0) ? "dphi0" : "dgamma0", fmt::format("{}", start),
                          fmt::format("rates up to {:.3g} rad/s for an integrated motion: {}", integrated_rate_max, why));
    throw value_error("g", fmt::format("{}", m.g),
                      fmt::format("a g/{} whose rate 2 sqrt(g/{}) is up to {:.3g} 1/s for an integrated motion (here "
                                  "{:.3g} 1/s): {}",
                                  m.is_double() ? "min(l1, l2)" : "l", m.is_double() ? "min(l1, l2)" : "l",
                                  integrated_rate_max, fall, why));
}

// Rounding-level error of a closed form: a few ulps of the largest angle (or rate, or energy),
// growing with the number of periods spanned (the phase w t is known to a relative eps).
struct rounding_scale {
    double periods = 0, angle = 1, rate = 0, energy = 0;
};
rounding_scale closed_form_scale(const model& m, std::span<const double> times, const std::vector<state4>& x) {
    rounding_scale r;
    r.rate = 2.0 * std::numbers::pi / m.time_scale();  // w, or the shorter arm's
    for (const auto& s : x) {  // NaN-blind, as fmax
        r.angle = std::max(r.angle, std::fabs(s[0]));
        r.rate = std::max(r.rate, std::fabs(s[1]));
    }
    // The energy at the start (the most a damped motion has), and for one pendulum at least w^2,
    // the energy per m l^2 of the bob's height.
    r.energy = (x.empty() ? 0.0 : std::fabs(energy(m, x.front()))) + (m.is_double() ? 0.0 : m.g / m.l);
    r.periods = times.empty() ? 0.0 : times.back() / m.time_scale();
    return r;
}

double closed_form_error(const model& m, std::span<const double> times, const std::vector<state4>& x) {
    const auto r = closed_form_scale(m, times, x);
    return 16.0 * eps * r.angle * (1.0 + r.periods);
}

// A closed form's trajectory: its error is that of rounding.
void closed_form_estimate(trajectory& tr, std::span<const double> times) {
    const auto r = closed_form_scale(tr.m, times, tr.x);
    const double f = 16.0 * eps * (1.0 + r.periods);
    tr.error_estimate = f * r.angle;
    tr.component_error = {f * r.angle, f * r.rate, 0.0, 0.0};
    tr.energy_error = f * r.energy;
    tr.error_basis = "closed form, rounding level";
}

// The larger of the angles' errors among a state's components' (phi's alone for one pendulum).
double angles_of(const model& m, const state4& e) { return m.is_double() ? std::fmax(e[0], e[2]) : e[0]; }

// The inputs' rounding's effect added to every estimate, and said so.
void add_input_spread(trajectory& tr, const input_spread& d) {
    tr.computation_error = tr.error_estimate;
    for (std::size_t k = 0; k < 4; ++k) tr.component_error[k] += d.component[k];
    tr.energy_error += d.energy;
    tr.input_error = angles_of(tr.m, d.component);
    tr.error_estimate = angles_of(tr.m, tr.component_error);
    tr.error_basis += ", and the inputs' rounding propagated";
}

// The trajectory into the open sim_log, timed from `t0`.
void log_trajectory(const trajectory& tr, std::chrono::steady_clock::time_point t0) {
    detail::sim_log_add({tr.used, tr.tol, tr.step, tr.error_estimate, tr.t.size(),
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
}

double max_angle_diff(const std::vector<state4>& a, const std::vector<state4>& b, bool two) {
    double e = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        e = std::fmax(e, std::fabs(a[i][0] - b[i][0]));
        if (two) e = std::fmax(e, std::fabs(a[i][2] - b[i][2]));
    }
    return e;
}

// Each component's and the energy's largest difference between two runs, times `factor`, into
// the trajectory's estimates (at least rounding level).
void estimate_from(trajectory& tr, const std::vector<state4>& other, double factor, std::span<const double> times) {
    state4 d{};
    double de = 0.0;
    for (std::size_t i = 0; i < tr.x.size(); ++i) {
        for (std::size_t k = 0; k < 4; ++k) d[k] = std::fmax(d[k], std::fabs(tr.x[i][k] - other[i][k]));
        de = std::fmax(de, std::fabs(energy(tr.m, tr.x[i]) - energy(tr.m, other[i])));
    }
    const auto r = closed_form_scale(tr.m, times, tr.x);
    const double f = 16.0 * eps * (1.0 + r.periods);
    for (std::size_t k = 0; k < 4; ++k) tr.component_error[k] = factor * d[k];
    tr.component_error[0] = std::fmax(tr.component_error[0], f * r.angle);
    tr.component_error[1] = std::fmax(tr.component_error[1], f * r.rate);
    tr.energy_error = std::fmax(factor * de, f * r.energy);
    tr.error_estimate = angles_of(tr.m, tr.component_error);
}

template <class Sys, class State>
void run_integration(trajectory& tr, const Sys& sys, const State& x0, std::span<const double> times,
                     const integrate_options& o, const initial_state& start) {
    auto to4 = [](const State& s) {
        state4 r{};
        std::copy(s.begin(), s.end(), r.begin());
        return r;
    };
    // One run's states, its steps and its right-hand side evaluations; touches nothing shared,
    // so that the estimate's run can go on another thread.
    struct run_out {
        std::vector<state4> x;
        std::size_t steps = 0, evals = 0;
    };
    const model& m = tr.m;
    auto run = [&m, &x0, times, &o, &sys, &to4](double tol, double step, method how) {
        if (has_dense_output(how)) {
            // Sampled straight into 4-element states (the same steps as integrate's; tested).
            dense_run r(m, how, to4(x0), tol, o.max_steps);
            std::vector<state4> out(times.size());
            r.sample(times, out);
            return run_out{std::move(out), r.steps(), r.rhs_evals()};
        }
        auto res = integrate(sys, x0, times, how, tol, step, o.max_steps);
        if constexpr (std::is_same_v<State, state4>) {
            return run_out{std::move(res.x), res.steps, res.rhs_evals};
        } else {
            std::vector<state4> out(res.x.size());
            std::transform(res.x.begin(), res.x.end(), out.begin(), to4);
            return run_out{std::move(out), res.steps, res.rhs_evals};
        }
    };
    // The estimate's run: halving a fixed step (Richardson), else a companion at tol/32, ~32x
    // more accurate. Bulirsch-Stoer's companion is dop853's: under stiff damping its
    // extrapolation's rounding leaves a bias that a second Bulirsch-Stoer run shares (true
    // errors 4-5x its own companion's difference at c = 1e4, w^2 = 980).
    const bool fixed = is_fixed_step(tr.used);
    const method companion = fixed ? tr.used : tr.used == method::bulirsch_stoer ? method::dop853 : tr.used;
    const double tight_tol = fixed ? 0.0 : tr.tol / 32.0, tight_step = fixed ? 0.5 * tr.step : 0.0;
    // Started first on its own thread where one is given: it is the longer run.
    std::future<run_out> beside;
    if (o.estimate_error && o.threads >= 2)
        beside = std::async(std::launch::async, [&run, tight_tol, tight_step, companion] { return run(tight_tol, tight_step, companion); });
    run_out main_run = run(tr.tol, tr.step, tr.used);
    tr.x = std::move(main_run.x);
    tr.steps = main_run.steps;
    tr.rhs_evals += main_run.evals;
    if (!o.estimate_error) {
        tr.error_basis = "not estimated";
        return;
    }
    // The inputs' effect is the problem's, whatever solves it: where a closed form exists it
    // gives that effect exactly and cheaply; elsewhere the variational equations. Computed here
    // while the estimate's run goes on beside; a failure of that run still comes first.
    const auto inputs = [&] { return tr.m.has_closed_form() ? closed_form_spread(tr.m, start, times) : integrated_spread(tr.m, start, times); };
    std::optional<input_spread> spread;
    std::exception_ptr spread_failed;
    if (beside.valid()) {
        try {
            spread = inputs();
        } catch (...) {
            spread_failed = std::current_exception();
        }
    }
    const run_out tight = beside.valid() ? beside.get() : run(tight_tol, tight_step, companion);
    if (spread_failed) std::rethrow_exception(spread_failed);
    tr.rhs_evals += tight.evals;
    if (fixed) {
        // Richardson: the error of step h is (x_h - x_{h/2}) 2^p / (2^p - 1).
        const double p = nominal_order(tr.used);
        estimate_from(tr, tight.x, std::pow(2.0, p) / (std::pow(2.0, p) - 1.0), times);
        tr.error_basis = fmt::format("step halving (Richardson, order {})", int(p));
    } else {
        estimate_from(tr, tight.x, 1.0, times);
        tr.error_basis = companion == tr.used ? "difference to a companion run at tol/32"
                                              : fmt::format("difference to a companion run by {} at tol/32", to_string(companion));
    }
    add_input_spread(tr, spread ? *spread : inputs());
}

}  // namespace

method resolved_method(const model& m, method how, double tol) {
    if (how != method::automatic) return how;
    if (m.has_closed_form()) return method::exact;
    // The cheapest method for the tolerance (kyvadlo bench sim / bench accuracy compare them):
    // dop853 for the double pendulum. Under stiff damping an explicit step is bounded by
    // stability, its cost growing with c whatever the tolerance, while rosenbrock4's grows only
    // as tol^(-1/4): hence rosenbrock4 from c = 10 w (1e-8 / tol)^(1/4), dopri5 between 10 w and
    // that bound, and under lighter damping dop853 at tight tolerances, dopri5 at looser ones.
    if (m.is_double()) return method::dop853;
    // rosenbrock4 takes no equation that depends on t.
    if (m.is_driven()) return tol <= 1e-9 ? method::dop853 : method::dopri5;
    const double stiff = 10.0 * std::fmax(1.0, std::pow(1e-8 / tol, 0.25));
    if (m.c >= stiff * m.omega()) return method::rosenbrock4;
    if (m.c >= 10.0 * m.omega()) return method::dopri5;
    return tol <= 1e-9 ? method::dop853 : method::dopri5;
}

void closed_form_fill(const model& m, const initial_state& s, std::span<const double> times, std::span<state4> out) {
    const double w2 = m.g / m.l;
    if (m.kind == model_kind::simple) {
        simple_exact(w2, s.phi0, s.dphi0).fill(times, out);
        return;
    }
    if (m.kind == model_kind::linear_driven) {
        linear_driven_fill(make_linear_drive(m), s.phi0, s.dphi0, times, out);
        return;
    }
    if (!m.has_closed_form()) throw std::logic_error("closed_form_fill: the model has no closed form");
    const double c = m.kind == model_kind::linear ? 0.0 : m.c;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const state2 x = linear_exact(w2, c, s.phi0, s.dphi0, times[i]);
        out[i] = {x[0], x[1], 0.0, 0.0};
    }
}

static trajectory simulate_unlogged(const model& m, const initial_state& s, std::span<const double> times,
                                    const integrate_options& o) {
    validate(m, s);
    validate_options(m, o, times, s);

    trajectory tr;
    tr.m = m;
    tr.t.assign(times.begin(), times.end());
    tr.used = resolved_method(m, o.how, o.tol);
    if (tr.used != method::exact) require_resolvable_rates(m, s);

    if (tr.used == method::exact) {
        tr.x.resize(times.size());
        closed_form_fill(m, s, times, tr.x);
        closed_form_estimate(tr, times);
        if (o.estimate_error) add_input_spread(tr, closed_form_spread(m, s, times, tr.x));
        return tr;
    }

    if (is_fixed_step(tr.used))
        tr.step = o.step > 0.0 ? o.step : default_fixed_step(m, o.tol);
    else
        tr.tol = o.tol;

    switch (m.kind) {
    case model_kind::linear:
    case model_kind::linear_damped:
        run_integration(tr, make_linear_rhs(m), state2{s.phi0, s.dphi0}, times, o, s);
        break;
    case model_kind::simple:
    case model_kind::damped:
        run_integration(tr, make_pendulum_rhs(m), state2{s.phi0, s.dphi0}, times, o, s);
        break;
    case model_kind::double_pendulum:
        run_integration(tr, make_double_rhs(m), state4{s.phi0, s.dphi0, s.gamma0, s.dgamma0},
                        times, o, s);
        break;
    case model_kind::driven:  // with the drive's work and the damping's loss, from 0
    case model_kind::linear_driven:
        run_integration(tr, make_driven_rhs(m), state4{s.phi0, s.dphi0, 0.0, 0.0}, times, o, s);
        break;
    }
    return tr;
}

trajectory simulate_exact(const model& m, simple_exact_samples& samples, std::span<const double> times) {
    if (m.kind != model_kind::simple) throw std::logic_error("simulate_exact: the closed form is of the simple pendulum");
    const auto t0 = std::chrono::steady_clock::now();
    trajectory tr;
    tr.m = m;
    tr.t.assign(times.begin(), times.end());
    tr.used = method::exact;
    tr.x.resize(times.size());
    samples.fill(times, std::span<state4>(tr.x));
    closed_form_estimate(tr, times);
    if (samples.truncation() > tr.error_estimate) {
        // The bound is the angle's; the rates' and the energy's stay at rounding level here
        // (only the angle's is logged).
        tr.error_estimate = tr.component_error[0] = samples.truncation();
        tr.error_basis = "closed form, its series truncated (the angle's bound)";
    }
    // The spread between closed forms evaluated alike (the sampler's may be a truncated series).
    add_input_spread(tr, closed_form_spread(m, samples.solution().start(), times));
    if (detail::sim_log_open()) log_trajectory(tr, t0);
    return tr;
}

void sample_exact(const model& m, simple_exact_samples& samples, std::span<const double> times, std::span<state4> out) {
    if (out.size() != times.size()) throw std::logic_error("sample_exact: as many states as times");
    if (!detail::sim_log_open()) return samples.fill(times, out);
    const trajectory tr = simulate_exact(m, samples, times);
    std::copy(tr.x.begin(), tr.x.end(), out.begin());
}

trajectory simulate(const model& m, const initial_state& s, std::span<const double> times,
                    const integrate_options& o) {
    if (!detail::sim_log_open()) return simulate_unlogged(m, s, times, o);
    // A report is being made: every trajectory estimates its error.
    integrate_options with_estimate = o;
    with_estimate.estimate_error = true;
    const auto t0 = std::chrono::steady_clock::now();
    trajectory tr = simulate_unlogged(m, s, times, with_estimate);
    log_trajectory(tr, t0);
    return tr;
}

namespace {
state4 start_of(const initial_state& s) { return {s.phi0, s.dphi0, s.gamma0, s.dgamma0}; }
const model& validated(const model& m, const initial_state& s, const integrate_options& o) {
    validate(m, s);
    validate_options(m, o, {});
    require_resolvable_rates(m, s);
    if (!has_dense_output(resolved_method(m, o.how, o.tol)))
        throw std::logic_error("dense_motion: the method must be dopri5, dop853 or rosenbrock4");
    return m;
}
}  // namespace

dense_motion::dense_motion(const model& m, const initial_state& s, const integrate_options& o)
    : m_(validated(m, s, o)), how_(resolved_method(m, o.how, o.tol)), tol_(o.tol), run_(m, how_, start_of(s), o.tol, o.max_steps) {
    if (detail::sim_log_open()) companion_ = std::make_unique<dense_run>(m, how_, start_of(s), o.tol / 32.0, o.max_steps);
}

void dense_motion::sample(std::span<const double> times, std::span<state4> out) {
    if (!companion_) return run_.sample(times, out);
    const auto t0 = std::chrono::steady_clock::now();
    run_.sample(times, out);
    trajectory tr;
    tr.m = m_;
    tr.t.assign(times.begin(), times.end());
    tr.used = how_;
    tr.tol = tol_;
    tr.x.assign(out.begin(), out.end());
    std::vector<state4> tight(times.size());
    companion_->sample(times, tight);
    tr.error_estimate = std::fmax(max_angle_diff(tr.x, tight, m_.is_double()), closed_form_error(m_, times, tr.x));
    log_trajectory(tr, t0);
}

}  // namespace kyvadlo::sim
