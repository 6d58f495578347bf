// The exact (Jacobi elliptic) solution of the simple pendulum for any initial state.
#include "core/error.hpp"
#include "helpers.hpp"
#include "sim/exact_simple.hpp"
#include "sim/period.hpp"

#include <doctest/doctest.h>

using namespace kyvadlo;
using namespace kyvadlo::test;
using sim::model_kind;

namespace {
double energy_spread(const sim::trajectory& tr) {
    double lo = 1e300, hi = -1e300;
    for (const auto& x : tr.x) {
        const double e = sim::energy(tr.m, x);
        lo = std::fmin(lo, e);
        hi = std::fmax(hi, e);
    }
    return hi - lo;
}
}  // namespace

TEST_CASE("simple exact: libration, rotation and near-separatrix states against long double") {
    const auto m = single(model_kind::simple);
    const double w = m.omega();
    struct start {
        std::string what;
        sim::initial_state s;
    };
    const start starts[] = {
        {"rest at 10 deg", {10 * deg, 0}},
        {"rest at 90 deg", {90 * deg, 0}},
        {"rest at 170 deg", {170 * deg, 0}},
        {"moving libration", {-40 * deg, 3.0}},
        {"libration from the bottom", {0.0, 1.9 * w}},
        {"rotation, positive", {0.0, 2.5 * w}},
        {"rotation, negative", {1.0, -3.0 * w}},
        {"rotation just above the separatrix", {0.0, 2 * w * (1 + 1e-6)}},
        {"libration just below the separatrix", {0.0, 2 * w * (1 - 1e-6)}},
        {"phi0 outside (-pi, pi]", {4 * pi + 0.5, 0.2}},
    };
    for (const auto& st : starts) {
        CAPTURE(st.what);
        const double t_end = 5 * m.time_scale();
        const auto ex = run(m, st.s, t_end, 1001, sim::method::exact);
        const auto ref = reference(m, st.s, t_end, 1001);
        CHECK(max_angle_diff(ex.x, ref) < 1e-10);
        CHECK(energy_spread(ex) < 1e-12 * (1 + std::fabs(sim::energy(m, ex.x[0]))));
        CHECK(ex.x[0][0] == doctest::Approx(st.s.phi0).epsilon(1e-15));
        CHECK(ex.x[0][1] == doctest::Approx(st.s.dphi0).scale(1).epsilon(1e-14));
    }
}

TEST_CASE("simple exact: a start exactly on the separatrix approaches the top") {
    // g/l = 9 makes w = 3 exact, so the start (0, 2w) has H = w^2 exactly in binary.
    const auto m = single(model_kind::simple, 0.0, 1.0, 9.0);
    const double w = 3.0;
    const sim::initial_state s{0.0, 2 * w};
    sim::simple_exact sol(m.g / m.l, s.phi0, s.dphi0);
    CHECK(sol.regime() == sim::motion_regime::separatrix);
    CHECK(std::isinf(sol.period()));
    const auto ex = run(m, s, 3.0, 301, sim::method::exact);
    const auto ref = reference(m, s, 3.0, 301);
    CHECK(max_angle_diff(ex.x, ref) < 1e-9);
    // phi(t) = 4 atan(tanh(w t / 2)) -> pi, monotonically
    for (std::size_t i = 1; i < ex.x.size(); ++i) REQUIRE(ex.x[i][0] > ex.x[i - 1][0]);
    CHECK(ex.x.back()[0] == doctest::Approx(4 * std::atan(std::tanh(0.5 * w * 3.0))).epsilon(1e-15));
    CHECK(ex.x.back()[0] < pi);
}

TEST_CASE("simple exact: regimes meet continuously at the separatrix") {
    const double w = std::sqrt(9.8);
    const sim::simple_exact on(w * w, 0.0, 2 * w);
    for (double d : {1e-8, 1e-12}) {
        const sim::simple_exact below(w * w, 0.0, 2 * w * (1 - d));
        const sim::simple_exact above(w * w, 0.0, 2 * w * (1 + d));
        CHECK(below.regime() == sim::motion_regime::libration);
        CHECK(above.regime() == sim::motion_regime::rotation);
        for (double t : {0.2, 1.0, 2.0}) {
            CHECK(below.at(t)[0] == doctest::Approx(on.at(t)[0]).epsilon(1e-5));
            CHECK(above.at(t)[0] == doctest::Approx(on.at(t)[0]).epsilon(1e-5));
        }
    }
}

TEST_CASE("simple exact: phi0 = pi - 1e-9 keeps its amplitude and period") {
    const auto m = single(model_kind::simple);
    const double phi0 = pi - 1e-9;
    const double T = sim::period_exact(phi0, m.l, m.g);
    const sim::simple_exact sol(m.g / m.l, phi0, 0.0);
    CHECK(sol.period() == doctest::Approx(T).epsilon(1e-13));
    // Half a period later the pendulum is at -phi0, a full period later back at phi0.
    CHECK(sol.at(0.5 * T)[0] == doctest::Approx(-phi0).epsilon(1e-13));
    CHECK(sol.at(T)[0] == doctest::Approx(phi0).epsilon(1e-13));
    CHECK(sol.at(10 * T)[0] == doctest::Approx(phi0).epsilon(1e-12));
    CHECK(std::fabs(sol.at(0.25 * T)[0]) < 1e-10);  // through the bottom at a quarter period
}

TEST_CASE("simple exact: the inverted equilibrium stays up as long as it should") {
    const auto m = single(model_kind::simple);
    // The double nearest pi is below pi by 1.2e-16 rad; the exact solution of that state
    // leaves the top at the rate w: after t the offset is about 1.2e-16 cosh(w t).
    const sim::simple_exact sol(m.g / m.l, pi, 0.0);
    const double dphi = std::sin(pi);  // pi - double(pi) = 1.2246e-16 to first order
    for (double t : {1.0, 3.0, 5.0}) {
        const double offset = sol.at(t)[0] - double(std::numbers::pi_v<long double>);
        CHECK(std::fabs(offset) < 4 * std::fabs(dphi) * std::cosh(m.omega() * t) + 1e-15);
    }
}

TEST_CASE("simple exact: lengths from 1 mm to 1 km") {
    for (double l : {1e-3, 1e-1, 1.0, 10.0, 1e3}) {
        CAPTURE(l);
        const auto m = single(model_kind::simple, 0.0, l);
        const sim::initial_state s{150 * deg, 0.0};
        const double t_end = 3 * m.time_scale();
        const auto ex = run(m, s, t_end, 301, sim::method::exact);
        CHECK(max_angle_diff(ex.x, reference(m, s, t_end, 301)) < 1e-10);
        const auto dp = run(m, s, t_end, 301, sim::method::dopri5, 1e-12);
        CHECK(max_angle_diff(ex.x, dp.x) < 1e-9);
    }
}

TEST_CASE("simple exact: 10^4 periods against the long-double integration") {
    const auto m = single(model_kind::simple);
    const sim::initial_state s{90 * deg, 0.0};
    const double T = sim::period_exact(s.phi0, m.l, m.g);
    const double t_end = 1e4 * T;
    const auto ex = run(m, s, t_end, 101, sim::method::exact);
    CHECK(max_angle_diff(ex.x, reference(m, s, t_end, 101)) < 1e-9);
    CHECK(ex.x.back()[0] == doctest::Approx(s.phi0).epsilon(1e-10));
}
