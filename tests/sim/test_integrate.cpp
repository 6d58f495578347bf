// Every stepper against the exact solution; convergence orders; sampling at exact times;
// honest error estimates; failures end in clear errors.
#include "helpers.hpp"
#include "sim/exact_simple.hpp"
#include "sim/period.hpp"

#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>

#include <doctest/doctest.h>

using namespace kyvadlo;
using namespace kyvadlo::test;
using sim::method;
using sim::model_kind;
namespace odeint = boost::numeric::odeint;

TEST_CASE("integrate: every method reaches the exact simple pendulum within its tolerance") {
    const auto m = single(model_kind::simple);
    for (double phi0 : {10 * deg, 90 * deg, 170 * deg}) {
        const sim::initial_state s{phi0, 0.0};
        const double t_end = 5 * sim::period_exact(phi0, m.l, m.g);
        const auto ex = run(m, s, t_end, 501, method::exact);
        for (method how : {method::dopri5, method::dop853, method::rosenbrock4, method::rkf78, method::bulirsch_stoer}) {
            for (double tol : {1e-8, 1e-11}) {
                CAPTURE(phi0);
                CAPTURE(sim::to_string(how));
                CAPTURE(tol);
                const auto tr = run(m, s, t_end, 501, how, tol);
                const double err = max_angle_diff(tr.x, ex.x);
                // The global error is the local tolerance amplified by the phase sensitivity,
                // which grows towards the separatrix (measured: ~5 tol at 10 deg, ~100 tol at
                // 90 deg, ~1e4 tol at 170 deg over 5 periods). The estimate says so honestly.
                CHECK(err < 2e5 * tol);
                CHECK(err <= 1.5 * tr.error_estimate + 1e-14);
                CHECK(tr.error_estimate <= 3 * err + 1e-14);
            }
        }
        for (method how : {method::rk4, method::symplectic}) {
            CAPTURE(sim::to_string(how));
            const auto tr = run(m, s, t_end, 501, how, 1e-10, m.time_scale() / 400);
            const double err = max_angle_diff(tr.x, ex.x);
            CHECK(err < 1e-5);
            CHECK(err <= 1.5 * tr.error_estimate + 1e-14);
            CHECK(tr.error_estimate <= 1.5 * err + 1e-14);
        }
    }
}

TEST_CASE("integrate: fixed-step orders by step halving match the nominal orders") {
    // The largest error over two periods, sampled on a grid common to h and h/2.
    const auto m = single(model_kind::simple);
    const sim::initial_state s{120 * deg, 0.0};
    const double T = sim::period_exact(s.phi0, m.l, m.g);
    const auto ex = run(m, s, 2 * T, 101, method::exact);
    for (method how : {method::rk4, method::symplectic}) {
        CAPTURE(sim::to_string(how));
        const double h = 2 * T / 400;
        const double e1 = max_angle_diff(run(m, s, 2 * T, 101, how, 1e-10, h, false).x, ex.x);
        const double e2 = max_angle_diff(run(m, s, 2 * T, 101, how, 1e-10, h / 2, false).x, ex.x);
        CHECK(std::log2(e1 / e2) == doctest::Approx(sim::nominal_order(how)).epsilon(0.1));
    }
}

TEST_CASE("integrate: the adaptive methods' steppers have their nominal orders at fixed steps") {
    // odeint's dopri5 (order 5) and rkf78 (order 8), stepped at fixed h and h/2.
    const auto m = single(model_kind::simple);
    const sim::initial_state s{120 * deg, 0.0};
    const double T = sim::period_exact(s.phi0, m.l, m.g);
    const double exact_end = sim::simple_exact(m.g / m.l, s.phi0, 0.0).at(T)[0];
    auto err_at = [&](auto stepper, int n) {
        sim::state2 x{s.phi0, 0.0};
        const double h = T / n;
        const auto sys = sim::make_pendulum_rhs(m);
        for (int i = 0; i < n; ++i) stepper.do_step(sys, x, i * h, h);
        return std::fabs(x[0] - exact_end);
    };
    const double p5 = std::log2(err_at(odeint::runge_kutta_dopri5<sim::state2>(), 50) /
                                err_at(odeint::runge_kutta_dopri5<sim::state2>(), 100));
    CHECK(p5 == doctest::Approx(5).epsilon(0.1));
    const double p8 = std::log2(err_at(odeint::runge_kutta_fehlberg78<sim::state2>(), 20) /
                                err_at(odeint::runge_kutta_fehlberg78<sim::state2>(), 40));
    CHECK(p8 == doctest::Approx(8).epsilon(0.1));
}

TEST_CASE("integrate: samples are taken at exactly the requested times") {
    const auto m = single(model_kind::simple);
    const sim::initial_state s{150 * deg, 0.5};
    const std::vector<double> times{0.0, 1e-9, 0.1234567, 0.5, 0.50001, 0.50001, 2.0, 3.3};
    const sim::simple_exact ex(m.g / m.l, s.phi0, s.dphi0);
    for (method how : {method::dopri5, method::dop853, method::rosenbrock4, method::rkf78, method::bulirsch_stoer, method::rk4, method::symplectic}) {
        CAPTURE(sim::to_string(how));
        sim::integrate_options o;
        o.how = how;
        o.tol = 1e-12;
        o.step = 1e-3;
        const auto tr = sim::simulate(m, s, times, o);
        REQUIRE(tr.t == times);
        for (std::size_t i = 0; i < times.size(); ++i)
            CHECK(tr.x[i][0] == doctest::Approx(ex.at(times[i])[0]).epsilon(1e-9));
    }
}

TEST_CASE("integrate: auto chooses the closed form where there is one, else dop853 (double) or by tolerance (damped)") {
    CHECK(run(single(model_kind::simple), {1, 0}, 1, 3, method::automatic).used == method::exact);
    CHECK(run(single(model_kind::linear), {1, 0}, 1, 3, method::automatic).used == method::exact);
    CHECK(run(single(model_kind::linear_damped, 1), {1, 0}, 1, 3, method::automatic).used == method::exact);
    CHECK(run(single(model_kind::damped, 1), {1, 0}, 1, 3, method::automatic, 1e-8).used == method::dopri5);
    CHECK(run(single(model_kind::damped, 1), {1, 0}, 1, 3, method::automatic, 1e-10).used == method::dop853);
    CHECK(run(double_pendulum(), {1, 0, 1, 0}, 1, 3, method::automatic).used == method::dop853);
}

TEST_CASE("integrate: impossible requests are refused before any work") {
    CHECK_THROWS_AS(run(single(model_kind::damped, 1), {1, 0}, 1, 3, method::exact), value_error);
    CHECK_THROWS_AS(run(double_pendulum(), {1, 0, 1, 0}, 1, 3, method::exact), value_error);
    CHECK_THROWS_AS(run(double_pendulum(), {1, 0, 1, 0}, 1, 3, method::symplectic), value_error);
    CHECK_THROWS_AS(run(single(model_kind::damped, 1), {1, 0}, 1, 3, method::symplectic), value_error);
    CHECK_THROWS_AS(run(single(model_kind::simple), {1, 0}, 1, 3, method::dopri5, 0.0), value_error);
    CHECK_THROWS_AS(run(single(model_kind::simple, 0.0, -1.0), {1, 0}, 1, 3, method::dopri5), value_error);
    CHECK_THROWS_AS(run(single(model_kind::simple, 0.0, 1.0, 0.0), {1, 0}, 1, 3, method::dopri5), value_error);
    CHECK_THROWS_AS(run(single(model_kind::damped, -1.0), {1, 0}, 1, 3, method::dopri5), value_error);
    CHECK_THROWS_AS(run(double_pendulum(0.0), {1, 0, 1, 0}, 1, 3, method::dopri5), value_error);
    CHECK_THROWS_AS(run(single(model_kind::simple), {std::nan(""), 0}, 1, 3, method::dopri5), value_error);
    CHECK_THROWS_AS(run(single(model_kind::simple), {1, INFINITY}, 1, 3, method::dopri5), value_error);
    // A symplectic run of the damped model with c = 0 is allowed: it is undamped.
    CHECK_NOTHROW(run(single(model_kind::damped, 0.0), {1, 0}, 1, 3, method::symplectic));
}

TEST_CASE("integrate: failures end in a clear numeric error, never a hang") {
    const std::vector<double> times{0.0, 10.0};
    sim::pendulum_rhs bad;
    bad.w2 = INFINITY;  // the state turns NaN at the first step
    for (method how : {method::dopri5, method::dop853, method::rosenbrock4, method::rkf78, method::bulirsch_stoer, method::rk4}) {
        CAPTURE(sim::to_string(how));
        CHECK_THROWS_AS(sim::integrate(bad, {1.0, 0.0}, times, how, 1e-8, 1e-2, 1000), numeric_error);
    }
    // Too many steps: refused, the limit named.
    sim::pendulum_rhs stiff;
    stiff.w2 = 1e12;
    try {
        sim::integrate(stiff, {1.0, 0.0}, times, method::dopri5, 1e-10, 0.0, 10000);
        FAIL("no error");
    } catch (const numeric_error& e) {
        CHECK(std::string(e.what()).find("10000 steps") != std::string::npos);
    }
    // A fixed-step run that would need more steps than allowed is refused before it starts.
    CHECK_THROWS_AS(sim::integrate(stiff, {1.0, 0.0}, times, method::rk4, 0.0, 1e-9, 1000), numeric_error);
}

TEST_CASE("simulate: times must be finite, ascending and >= 0; the first wrong one is named") {
    const auto m = single(model_kind::damped);
    sim::integrate_options o;
    o.how = method::dopri5;
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    auto wrong = [&](std::vector<double> times) -> std::string {
        try {
            (void)sim::simulate(m, {0.5, 0, 0, 0}, times, o);
        } catch (const value_error& e) {
            CHECK(e.name() == "times");
            return e.value();
        }
        return "accepted";
    };
    CHECK(wrong({0, 0.5, 0.5, 1.0}) == "accepted");
    CHECK(wrong({0, 1.0, 0.5, 2.0}) == "0.5");
    CHECK(wrong({-1.0, 0.0, 1.0}) == "-1");
    CHECK(wrong({0, 1.0, nan, 2.0}) == "nan");
    CHECK(wrong({0, 1.0, inf}) == "inf");
    CHECK(wrong({0, 2.0, 3.0, 1.0, 0.5}) == "1");
}

TEST_CASE("methods: one table for names, orders and where each applies") {
    using sim::method;
    for (auto m : {method::automatic, method::exact, method::dopri5, method::dop853, method::rosenbrock4, method::rkf78,
                   method::bulirsch_stoer, method::symplectic, method::rk4}) {
        CAPTURE(sim::to_string(m));
        CHECK(sim::parse_method(sim::to_string(m)) == m);
        CHECK(sim::method_names().find(std::string(sim::to_string(m))) != std::string::npos);
    }
    CHECK_FALSE(sim::parse_method("euler"));
    CHECK(sim::nominal_order(method::dop853) == 8);
    CHECK(sim::is_fixed_step(method::symplectic));
    CHECK(sim::has_dense_output(method::rosenbrock4));
    const sim::method_target dbl{true, false, false}, damped{false, true, false}, simple{false, false, true};
    CHECK_THROWS_AS(sim::require_applicable(method::symplectic, dbl), value_error);
    CHECK_THROWS_AS(sim::require_applicable(method::symplectic, damped), value_error);
    CHECK_THROWS_AS(sim::require_applicable(method::rosenbrock4, dbl), value_error);
    CHECK_THROWS_AS(sim::require_applicable(method::exact, damped), value_error);
    CHECK_NOTHROW(sim::require_applicable(method::symplectic, simple));
    CHECK_NOTHROW(sim::require_applicable(method::rosenbrock4, damped));
    try {
        sim::require_applicable(method::rosenbrock4, dbl);
    } catch (const value_error& e) {
        CHECK(e.allowed().find("dop853") != std::string::npos);  // the message lists what applies ...
        CHECK(e.allowed().find("symplectic,") == std::string::npos);  // ... and not what does not
    }
    // The integrators refuse the same, whoever calls them.
    const std::vector<double> t{0.0, 1.0};
    CHECK_THROWS_AS(sim::integrate(sim::make_double_rhs(double_pendulum()), {1, 0, 0, 0}, t, method::symplectic, 1e-8, 0.01, 1000),
                    value_error);
}
