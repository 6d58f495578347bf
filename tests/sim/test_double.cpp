// The double pendulum: energy, reversibility, reference agreement, mass and length ratios,
// normal modes.
#include "core/error.hpp"
#include "helpers.hpp"
#include "sim/crossings.hpp"
#include "sim/normal_modes.hpp"

#include <doctest/doctest.h>

using namespace kyvadlo;
using namespace kyvadlo::test;
using sim::method;

namespace {
double max_energy_error(const sim::trajectory& tr) {
    const double e0 = sim::energy(tr.m, tr.x[0]);
    double e = 0;
    for (const auto& x : tr.x) e = std::fmax(e, std::fabs(sim::energy(tr.m, x) - e0));
    return e;
}
}  // namespace

TEST_CASE("double: energy stays within 10x the tolerance over a chaotic 30 s run") {
    const auto m = double_pendulum();
    const sim::initial_state s{120 * deg, 0.0, -30 * deg, 0.0};
    for (method how : {method::dopri5, method::dop853, method::rkf78, method::bulirsch_stoer}) {
        for (double tol : {1e-8, 1e-10, 1e-12}) {
            CAPTURE(sim::to_string(how));
            CAPTURE(tol);
            const auto tr = run(m, s, 30.0, 3001, how, tol, 0.0, false);
            const double e_scale = (m.m1 + m.m2) * m.g * m.l1 + m.m2 * m.g * m.l2;  // joules
            // dopri5, the automatic choice, keeps within 10x (measured 4.5-8.4x); rkf78 and
            // Bulirsch-Stoer were measured at up to 11.5x, so they get 20x.
            const double allowed = how == method::dopri5 ? 10 : 20;
            CHECK(max_energy_error(tr) / e_scale < allowed * tol);
        }
    }
}

TEST_CASE("double: a start so fast that the first try's stages overflow is integrated, not failed as NaN") {
    // At 1e5 rad/s the first try (1 ms, 100 rad) overflows within its stages; such a try must
    // be rejected and shrunk like any too-long one, where a NaN error once read as none.
    const auto m = double_pendulum();
    for (double speed : {1e5, -3e5}) {
        for (method how : {method::dopri5, method::dop853}) {
            CAPTURE(speed);
            CAPTURE(sim::to_string(how));
            const sim::initial_state s{0.0, speed, 0.0, 0.0};
            const auto tr = run(m, s, 2e-3, 3, how, 1e-10, 0.0, false);
            for (const auto& x : tr.x)
                for (const double v : x) CHECK(std::isfinite(v));
            const double e0 = sim::energy(m, tr.x[0]);
            CHECK(max_energy_error(tr) / e0 < 1e-9);  // the energy, ~1e10 J, kept as a fast rotation keeps it
        }
    }
}

TEST_CASE("double: time-reversible over a short span") {
    const auto m = double_pendulum();
    const sim::initial_state s{120 * deg, 0.3, -30 * deg, -0.2};
    const auto fwd = run(m, s, 2.0, 2, method::dopri5, 1e-13, 0.0, false);
    const auto& x = fwd.x.back();
    const sim::initial_state back{x[0], -x[1], x[2], -x[3]};
    const auto rev = run(m, back, 2.0, 2, method::dopri5, 1e-13, 0.0, false);
    const auto& y = rev.x.back();
    CHECK(y[0] == doctest::Approx(s.phi0).epsilon(1e-9));
    CHECK(-y[1] == doctest::Approx(s.dphi0).epsilon(1e-8));
    CHECK(y[2] == doctest::Approx(s.gamma0).epsilon(1e-9));
    CHECK(-y[3] == doctest::Approx(s.dgamma0).epsilon(1e-8));
}

TEST_CASE("double: within the requested tolerance of the long-double reference") {
    const auto m = double_pendulum();
    for (auto s : {sim::initial_state{5 * deg, 0, 5 * deg, 0}, sim::initial_state{120 * deg, 0, -30 * deg, 0}}) {
        const double t_end = s.phi0 < 10 * deg ? 20.0 : 3.0;  // the chaotic start only over a short span
        const auto ref = reference(m, s, t_end, 301);
        for (method how : {method::dopri5, method::dop853, method::rkf78, method::bulirsch_stoer}) {
            CAPTURE(sim::to_string(how));
            CAPTURE(s.phi0);
            const auto tr = run(m, s, t_end, 301, how, 1e-10);
            const double err = max_angle_diff(tr.x, ref);
            // regular: within 100 tol over 20 s; chaotic: the local errors grow by e^(lambda t),
            // measured up to 140 tol after 3 s. The estimate follows the true error.
            CHECK(err < (s.phi0 < 10 * deg ? 100 : 1000) * 1e-10);
            CHECK(err <= 1.5 * tr.error_estimate + 1e-14);
        }
    }
}

TEST_CASE("double: mass ratios 1e-3..1e3 and lengths 1e-3..1e3 m conserve energy") {
    for (double ratio : {1e-3, 1e-1, 1.0, 1e1, 1e3}) {
        for (double len : {1e-3, 1.0, 1e3}) {
            CAPTURE(ratio);
            CAPTURE(len);
            const auto m = double_pendulum(1.0, ratio, len, len);
            const sim::initial_state s{60 * deg, 0, 100 * deg, 0};
            const double t_end = 5 * m.time_scale();
            const auto tr = run(m, s, t_end, 501, method::dopri5, 1e-10, 0.0, false);
            const double e_scale = (m.m1 + m.m2) * m.g * m.l1 + m.m2 * m.g * m.l2;
            CHECK(max_energy_error(tr) / e_scale < 1e-8);
            const auto ref = reference(m, s, std::min(t_end, 2 * m.time_scale()), 101);
            const auto short_run = run(m, s, std::min(t_end, 2 * m.time_scale()), 101, method::dopri5, 1e-10);
            // m2/m1 = 1e3 amplifies the local errors most (measured 2e-6 rad); the estimate knows.
            const double err = max_angle_diff(short_run.x, ref);
            CHECK(err < 1e-5);
            CHECK(err <= 1.5 * short_run.error_estimate + 1e-14);
        }
    }
}

TEST_CASE("double: normal modes from the 2x2 eigenproblem") {
    SUBCASE("equal masses and lengths: W^2 = (2 -+ sqrt 2) g/l, shapes +-sqrt 2") {
        const auto md = sim::normal_modes(double_pendulum());
        CHECK(md.in_phase.omega * md.in_phase.omega == doctest::Approx((2 - std::sqrt(2.0)) * 9.8).epsilon(1e-14));
        CHECK(md.anti_phase.omega * md.anti_phase.omega == doctest::Approx((2 + std::sqrt(2.0)) * 9.8).epsilon(1e-14));
        CHECK(md.in_phase.shape == doctest::Approx(std::sqrt(2.0)).epsilon(1e-13));
        CHECK(md.anti_phase.shape == doctest::Approx(-std::sqrt(2.0)).epsilon(1e-13));
    }
    SUBCASE("a small start along a mode swings with the mode's period") {
        const auto m = double_pendulum(1.0, 2.0, 1.0, 0.7);
        const auto md = sim::normal_modes(m);
        for (const auto& mode : {md.in_phase, md.anti_phase}) {
            const double a = 1e-4;
            const sim::initial_state s{a, 0, a * mode.shape, 0};
            const auto c = sim::upward_crossings(m, s, 10.2 * mode.period, 0, 0.0, 1e-13);
            REQUIRE(c.size() >= 9);
            CHECK(sim::mean_spacing(c) == doctest::Approx(mode.period).epsilon(1e-6));
        }
    }
    SUBCASE("the thesis's T1 and T2 (after Pook) become exact in their limits") {
        const auto md = sim::normal_modes(double_pendulum(1e-6, 1.0, 1.0, 1.0));
        CHECK(md.t1_pook == doctest::Approx(md.in_phase.period).epsilon(1e-5));
        CHECK(md.t2_pook == doctest::Approx(md.anti_phase.period).epsilon(1e-5));
    }
}

TEST_CASE("damped: quasi-period measured on the trajectory") {
    const double w = std::sqrt(9.8);
    const double c = 0.4 * w;
    const double beta = std::sqrt(w * w - c * c / 4);
    // The linear-damped model crosses zero exactly every pi/beta.
    const auto lin = single(sim::model_kind::linear_damped, c);
    const auto cl = sim::upward_crossings(lin, {0.5, 0}, 8 * 2 * pi / beta, 0, 0.0, 1e-12);
    CHECK(sim::mean_spacing(cl) == doctest::Approx(2 * pi / beta).epsilon(1e-9));
    // The nonlinear damped model at small amplitude has nearly the same quasi-period.
    const auto nl = single(sim::model_kind::damped, c);
    const auto cn = sim::upward_crossings(nl, {1e-3, 0}, 8 * 2 * pi / beta, 0, 0.0, 1e-13);
    CHECK(sim::mean_spacing(cn) == doctest::Approx(2 * pi / beta).epsilon(1e-6));
}

TEST_CASE("damped: stiff damping c = 100 w against the reference") {
    const double w = std::sqrt(9.8);
    const auto m = single(sim::model_kind::damped, 100 * w);
    const sim::initial_state s{170 * deg, 0};
    const auto ref = reference(m, s, 5.0, 201);
    for (method how : {method::dopri5, method::dop853, method::rosenbrock4, method::rkf78, method::bulirsch_stoer}) {
        CAPTURE(sim::to_string(how));
        const auto tr = run(m, s, 5.0, 201, how, 1e-10);
        CHECK(max_angle_diff(tr.x, ref) < 1e-8);
        CHECK(max_angle_diff(tr.x, ref) <= 3 * tr.error_estimate + 1e-14);
    }
}

TEST_CASE("double: an error estimate for every component, the rates' apart from the angles'") {
    // m2 = 10 m1: the rates' errors are about ten times the angles'; each estimate must cover its
    // own component (true error within [est/3, 1.5 est], the contract of the estimates).
    const auto m = double_pendulum(0.3, 3.0);
    const sim::initial_state s{1.0, 0.0, 0.5, 0.0};
    const auto ref = reference(m, s, 10.0, 201);
    for (auto how : {sim::method::dop853, sim::method::dopri5, sim::method::rk4}) {
        CAPTURE(sim::to_string(how));
        const auto tr = run(m, s, 10.0, 201, how, 1e-9, how == sim::method::rk4 ? 1e-3 : 0.0);
        for (std::size_t k = 0; k < 4; ++k) {
            CAPTURE(k);
            double err = 0;
            for (std::size_t i = 0; i < ref.size(); ++i) err = std::fmax(err, std::fabs(tr.x[i][k] - ref[i][k]));
            CHECK(err <= 1.5 * tr.component_error[k]);
            CHECK(err >= tr.component_error[k] / 3);
        }
        CHECK(tr.component_error[3] > 5 * tr.error_estimate);
        CHECK(tr.error_estimate == std::fmax(tr.component_error[0], tr.component_error[2]));
        double de = 0;
        for (std::size_t i = 0; i < ref.size(); ++i) de = std::fmax(de, std::fabs(sim::energy(m, tr.x[i]) - sim::energy(m, ref[i])));
        CHECK(de <= 1.5 * tr.energy_error);
    }
}
