// The closed forms of the linear models against independent long-double integrations, and
// their behaviour through critical damping.
#include "core/error.hpp"
#include "helpers.hpp"
#include "sim/exact_linear.hpp"

#include <doctest/doctest.h>

using namespace kyvadlo;
using namespace kyvadlo::test;
using sim::model_kind;

TEST_CASE("linear: closed form equals the long-double integration (tolerance 1e-12 rad)") {
    const auto m = single(model_kind::linear);
    const sim::initial_state s{0.3, -0.7};
    const double t_end = 20 * m.time_scale();
    const auto ex = run(m, s, t_end, 2001, sim::method::exact);
    CHECK(max_angle_diff(ex.x, reference(m, s, t_end, 2001)) < 1e-12);
    CHECK(ex.used == sim::method::exact);
    CHECK(ex.error_estimate < 1e-13);
}

TEST_CASE("linear-damped: every damping regime against the long-double integration") {
    // under-damped, just under/at/over critical, over-damped, strongly over-damped
    const double w = std::sqrt(9.8);
    for (double ratio : {0.1, 0.5, 1.0 - 1e-9, 1.0, 1.0 + 1e-9, 1.5, 10.0, 50.0}) {
        CAPTURE(ratio);
        const auto m = single(model_kind::linear_damped, 2 * w * ratio);
        const sim::initial_state s{1.0, 2.0};
        const double t_end = 5 * m.time_scale();
        const auto ex = run(m, s, t_end, 501, sim::method::exact);
        const auto ref = reference(m, s, t_end, 501);
        CHECK(max_angle_diff(ex.x, ref) < 1e-12);
        for (std::size_t i = 0; i < ref.size(); ++i)
            REQUIRE(std::fabs(ex.x[i][1] - ref[i][1]) < 1e-11);
    }
}

TEST_CASE("linear-damped: continuous through c = 2w (no cancellation blow-up)") {
    const double w = std::sqrt(9.8);
    for (double t : {0.01, 0.3, 1.0, 3.0, 10.0, 40.0}) {
        CAPTURE(t);
        const auto crit = sim::linear_exact(w * w, 2 * w, 1.0, 0.5, t);
        // critically damped closed form: (phi0 + (v0 + w phi0) t) e^{-w t}
        const double expected = (1.0 + (0.5 + w) * t) * std::exp(-w * t);
        CHECK(crit[0] == doctest::Approx(expected).epsilon(1e-13));
        for (double dc : {1e-15, 1e-12, 1e-9, 1e-6}) {
            const auto below = sim::linear_exact(w * w, 2 * w * (1 - dc), 1.0, 0.5, t);
            const auto above = sim::linear_exact(w * w, 2 * w * (1 + dc), 1.0, 0.5, t);
            // The solution depends smoothly on c: the change is O(dc), with no 1/sqrt(dc) noise.
            const double scale = std::fabs(expected) + 1e-300;
            CHECK(std::fabs(below[0] - crit[0]) <= 10 * dc * (1 + w * t) * w * t * scale + 1e-15 * scale);
            CHECK(std::fabs(above[0] - crit[0]) <= 10 * dc * (1 + w * t) * w * t * scale + 1e-15 * scale);
        }
    }
}

TEST_CASE("linear-damped: c = 100 w decays on the slow mode without overflow") {
    const double w = std::sqrt(9.8);
    const auto m = single(model_kind::linear_damped, 100 * w);
    const sim::initial_state s{1.0, 0.0};
    const double t_end = 200.0;  // long past the fast mode's 1/(100 w)
    const auto ex = run(m, s, t_end, 201, sim::method::exact);
    for (const auto& x : ex.x) REQUIRE(std::isfinite(x[0]));
    // slow rate l1 = -w^2 / (a + sqrt(a^2 - w^2)), a = 50 w
    const double a = 50 * w, l1 = -w * w / (a + std::sqrt(a * a - w * w));
    const double A = (0.0 + (a + std::sqrt(a * a - w * w)) * 1.0) / (2 * std::sqrt(a * a - w * w));
    CHECK(ex.x.back()[0] == doctest::Approx(A * std::exp(l1 * t_end)).epsilon(1e-12));
    const auto ref = reference(m, s, 10.0, 101);
    CHECK(max_angle_diff(run(m, s, 10.0, 101, sim::method::exact).x, ref) < 1e-12);
}

TEST_CASE("linear: the slip lambda^2 + w = 0 of Sec. 3.1 is not reproduced") {
    // The linear solution oscillates at w (roots of lambda^2 + w^2 = 0), so its period is
    // 2 pi / w = 2 pi sqrt(l/g), not 2 pi / sqrt(w). l = 4 m makes the two differ.
    const auto m = single(model_kind::linear, 0.0, 4.0);
    const double T = 2 * pi * std::sqrt(4.0 / 9.8);
    const auto tr = run(m, {0.1, 0.0}, T, 2, sim::method::exact);
    CHECK(tr.x.back()[0] == doctest::Approx(0.1).epsilon(1e-13));
    CHECK(tr.x.back()[1] == doctest::Approx(0.0).scale(1.0).epsilon(1e-13));
}
