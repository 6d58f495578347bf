#include "sim/work_precision.hpp"

#include "core/error.hpp"
#include "sim/exact_simple.hpp"
#include "sim/integrate.hpp"
#include "sim/models.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace {

double period_of(const model& m) { return m.time_scale(); }  // T0 = 2 pi sqrt(l / g)

double error_of(const accuracy_case& c, const std::vector<state4>& x, const std::vector<state4>& ref) {
    double err = 0;
    if (c.energy) {
        const double e0 = energy(c.m, ref.front());
        for (const auto& s : x) err = std::max(err, std::fabs(energy(c.m, s) - e0) / std::fabs(e0));
        return err;
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
        err = std::max(err, std::fabs(x[i][0] - ref[i][0]));
        if (c.m.is_double()) err = std::max(err, std::fabs(x[i][2] - ref[i][2]));
    }
    return err;
}

}  // namespace

std::vector<accuracy_case> accuracy_cases(double long_periods) {
    constexpr double deg = std::numbers::pi / 180.0;
    std::vector<accuracy_case> out;
    model simple;
    simple.kind = model_kind::simple;
    const double t0 = period_of(simple);
    for (double a : {10.0, 90.0, 170.0, 179.99})
        out.push_back({fmt::format("simple {:g} deg", a), simple, {a * deg, 0, 0, 0}, 10 * t0, false});
    out.push_back({"simple rotating (v0 = 2.5 w)", simple, {0, 2.5 * simple.omega(), 0, 0}, 10 * t0, false});
    for (double c : {0.5, 2.0, 20.0}) {
        model d;
        d.kind = model_kind::damped;
        d.c = c * d.omega();
        out.push_back({fmt::format("damped c = {:g} w from 90 deg", c), d, {90 * deg, 0, 0, 0}, 10 * t0, false});
    }
    model dp;
    dp.kind = model_kind::double_pendulum;
    out.push_back({"double 5 deg (regular)", dp, {5 * deg, 0, 5 * deg, 0}, 10 * period_of(dp), false});
    out.push_back({"double 120/-30 deg (chaotic) to 2 s", dp, {120 * deg, 0, -30 * deg, 0}, 2.0, false});
    out.push_back({fmt::format("simple 170 deg: energy over {:g} periods", long_periods), simple,
                   {170 * deg, 0, 0, 0}, long_periods * t0, true});
    return out;
}

accuracy_reference reference_for(const accuracy_case& c, const std::vector<double>& times) {
    accuracy_reference r;
    const state4 x0{c.s.phi0, c.s.dphi0, c.s.gamma0, c.s.dgamma0};
    if (c.m.kind == model_kind::simple) {
        // The closed form evaluated sample by sample by the Landen descent (within 2.5 ulp of
        // a 50-digit evaluation, tests/sim/test_exact_multiprecision.cpp); the exact method's
        // points step between samples by the addition theorems, so their error is measured.
        const simple_exact ex(c.m.g / c.m.l, c.s.phi0, c.s.dphi0);
        for (double t : times) {
            const state2 x = ex.at(t);
            r.x.push_back({x[0], x[1], 0, 0});
        }
        r.basis = "closed form, sample by sample";
        return r;
    }
    r.x = integrate_reference(c.m, x0, times);
    r.basis = "rkf78 in long double at 1e-17";
    // Its own error, bounded by the same integration at 3e-19 (near long double's epsilon).
    const auto tighter = integrate_reference(c.m, x0, times, 3e-19L);
    for (std::size_t i = 0; i < times.size(); ++i) {
        r.own_error = std::max(r.own_error, std::fabs(tighter[i][0] - r.x[i][0]));
        if (c.m.is_double()) r.own_error = std::max(r.own_error, std::fabs(tighter[i][2] - r.x[i][2]));
    }
    return r;
}

accuracy_result work_precision(const accuracy_case& c, std::size_t samples, int repeat) {
    const auto times = sample_times(c.t_end, samples);
    const accuracy_reference ref = reference_for(c, times);
    accuracy_result result{{}, ref.basis, ref.own_error};
    std::vector<accuracy_point>& out = result.points;
    auto run = [&](method how, double tol, double spp) {
        integrate_options o;
        o.how = how;
        o.estimate_error = false;
        if (tol > 0) o.tol = tol;
        if (spp > 0) o.step = period_of(c.m) / spp;
        o.max_steps = 2'000'000'000;
        std::vector<double> ms;
        trajectory tr;
        try {
            for (int r = 0; r < std::max(1, repeat); ++r) {
                const auto t0 = std::chrono::steady_clock::now();
                tr = simulate(c.m, c.s, times, o);
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            }
        } catch (const numeric_error&) {
            // Diverged (rk4 beyond its stability limit on the stiffly damped pendulum): a point
            // with an infinite error, kept so that the report says so.
            out.push_back({c.name, how, how, tol, spp, std::numeric_limits<double>::infinity(), 0, 0, times.size()});
            return;
        }
        std::sort(ms.begin(), ms.end());
        out.push_back({c.name, how, tr.used, tol, spp, error_of(c, tr.x, ref.x), ms[ms.size() / 2], tr.rhs_evals, times.size()});
    };
    const bool exact = c.m.has_closed_form();
    const bool separable = c.m.kind == model_kind::simple || c.m.kind == model_kind::linear;
    if (exact) run(method::exact, 0, 0);
    // The long run compares how energy drifts: the higher-order adaptive methods add nothing
    // there but minutes.
    std::vector<method> adaptive = c.energy ? std::vector<method>{method::dopri5}
                                            : std::vector<method>{method::dopri5, method::dop853, method::rkf78, method::bulirsch_stoer};
    if (!c.m.is_double() && !c.energy) adaptive.push_back(method::rosenbrock4);  // single pendulum only
    for (method how : adaptive)
        for (double tol : {1e-4, 1e-6, 1e-8, 1e-10, 1e-12}) run(how, tol, 0);
    for (double spp : {25.0, 50.0, 100.0, 200.0, 400.0, 800.0}) {
        run(method::rk4, 0, spp);
        if (separable) run(method::symplectic, 0, spp);
    }
    run(method::automatic, 0, 0);
    return result;
}

}  // namespace kyvadlo::sim
