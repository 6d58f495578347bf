#include "sim/exact_simple.hpp"
#include "sim/models.hpp"
#include "sim/rosenbrock4.hpp"

#include "helpers.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace kyvadlo;
using namespace kyvadlo::test;
using sim::method;

namespace {

struct one_step {
    double step_error;   // |phi(h) - exact| after one step of length h
    double dense_error;  // |phi(h/2) - exact| from the dense output
};

// One step of length h of the pendulum from 120 deg, against the closed form (a tolerance so
// loose that the step is accepted as tried).
one_step step_of(double h) {
    sim::pendulum_rhs sys;
    sys.w2 = 9.81;
    const sim::simple_exact ex(sys.w2, 120 * deg, 0.0);
    sim::rosenbrock4_dense<2, sim::pendulum_rhs> st(sys, 1e300);
    st.initialize({120 * deg, 0.0}, 0.0, h);
    REQUIRE(st.do_step());
    REQUIRE(st.current_time() == h);
    std::array<double, 2> mid{};
    st.calc_state(h / 2, mid);
    return {std::fabs(st.current_state()[0] - ex.at(h)[0]), std::fabs(mid[0] - ex.at(h / 2)[0])};
}

}  // namespace

TEST_CASE("rosenbrock4: one step's error falls as h^5 or faster, the dense output's as h^4") {
    // Halving h divides a local error of order p + 1 by 2^(p+1): 32 for the 4th-order step, 16
    // for the 3rd-order dense output. From rest the step's error even falls as h^6 (measured
    // ratios 65-66 from h = 0.05 down: the turning point's symmetry), so the step is checked for
    // at least order 4. A wrong coefficient or a wrong Jacobian drops the orders.
    const double h = 0.025;
    const auto big = step_of(h), small = step_of(h / 2);
    CAPTURE(big.step_error);
    CAPTURE(small.step_error);
    CAPTURE(big.dense_error);
    CAPTURE(small.dense_error);
    REQUIRE(small.step_error > 1e-13);
    const double step_ratio = big.step_error / small.step_error;
    const double dense_ratio = big.dense_error / small.dense_error;
    CHECK(step_ratio > 0.6 * 32);
    CHECK(dense_ratio > 0.6 * 16);
    CHECK(dense_ratio < 1.6 * 16);
}

TEST_CASE("rosenbrock4: stiff damping within its tolerance of the reference, in a fraction of dopri5's evaluations") {
    // c = 20 w and 100 w from 170 deg over 5 s: the fast decay bounds dopri5's step by
    // stability whatever the tolerance; rosenbrock4's steps follow the slow creep.
    // Measured: 924 against 1844 evaluations at 20 w, 460 against 6512 at 100 w.
    for (const auto& [cw, share] : {std::pair{20.0, 0.6}, std::pair{100.0, 0.1}}) {
        const double c_over_w = cw;  // CAPTURE cannot take a structured binding (clang)
        CAPTURE(c_over_w);
        const auto m = single(sim::model_kind::damped, c_over_w * std::sqrt(9.8));
        const sim::initial_state s{170 * deg, 0};
        const auto ref = reference(m, s, 5.0, 201);
        const auto ros = run(m, s, 5.0, 201, method::rosenbrock4, 1e-7);
        const auto dp = run(m, s, 5.0, 201, method::dopri5, 1e-7);
        const double err = max_angle_diff(ros.x, ref);
        CAPTURE(err);
        CAPTURE(ros.rhs_evals);
        CAPTURE(dp.rhs_evals);
        CHECK(err < 1e-6);
        CHECK(err <= 3 * ros.error_estimate + 1e-14);
        CHECK(ros.error_estimate <= 3 * err + 1e-14);
        // Evaluations of both runs (each with its companion at tol/32).
        CHECK(double(ros.rhs_evals) < share * double(dp.rhs_evals));
    }
}

TEST_CASE("rosenbrock4: auto takes it where the damping is stiff for the tolerance") {
    const double w = std::sqrt(9.8);
    CHECK(run(single(sim::model_kind::damped, 20 * w), {1, 0}, 1, 3, method::automatic, 1e-6).used == method::rosenbrock4);
    CHECK(run(single(sim::model_kind::damped, 20 * w), {1, 0}, 1, 3, method::automatic, 1e-10).used == method::dopri5);
    CHECK(run(single(sim::model_kind::damped, 40 * w), {1, 0}, 1, 3, method::automatic, 1e-10).used == method::rosenbrock4);
    CHECK(run(single(sim::model_kind::damped, 60 * w), {1, 0}, 1, 3, method::automatic, 1e-12).used == method::dopri5);
    CHECK(run(single(sim::model_kind::damped, 1e5 * w), {1, 0}, 1, 3, method::automatic, 1e-12).used == method::rosenbrock4);
    CHECK(run(single(sim::model_kind::damped, 2 * w), {1, 0}, 1, 3, method::automatic, 1e-6).used == method::dopri5);
    CHECK(run(single(sim::model_kind::damped, 9.9 * w), {1, 0}, 1, 3, method::automatic, 1e-6).used == method::dopri5);
    CHECK_THROWS_AS(run(double_pendulum(), {1, 0, 1, 0}, 1, 3, method::rosenbrock4), value_error);
}
