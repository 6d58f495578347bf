#include "sim/dop853.hpp"
#include "sim/exact_simple.hpp"
#include "sim/models.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>

using namespace kyvadlo;

namespace {

constexpr double deg = 3.14159265358979323846 / 180;

struct one_step {
    double step_error;   // |x(h) - exact| after one step of length h
    double dense_error;  // |x(h/2) - exact| from the dense output
};

// x0' = 8 t^7, x1' = 7 t^6: an 8th-order step integrates a polynomial of degree 7 exactly, the
// 7th-order dense output one of degree 6 at any point of the step. The stages' times matter here
// (the pendulum's equations do not depend on t).
struct quadrature_rhs {
    void operator()(const std::array<double, 2>&, std::array<double, 2>& dx, double t) const {
        dx[0] = 8 * std::pow(t, 7);
        dx[1] = 7 * std::pow(t, 6);
    }
};

// One step of length h from x0 (a tolerance so loose that the step is accepted as tried).
template <class Sys, class Exact>
one_step step_of(Sys sys, std::array<double, 2> x0, Exact exact, double h) {
    sim::dop853_dense<2, Sys> st(sys, 1e300);
    st.initialize(x0, 0.0, h);
    REQUIRE(st.do_step());
    REQUIRE(st.current_time() == h);
    std::array<double, 2> mid{};
    st.calc_state(h / 2, mid);
    return {std::fabs(st.current_state()[0] - exact(h)), std::fabs(mid[0] - exact(h / 2))};
}

// Halving h divides a local error of order p + 1 by 2^(p+1): 512 for the 8th-order step, 256
// for the 7th-order dense output.
void check_orders(const one_step& big, const one_step& small) {
    CAPTURE(big.step_error);
    CAPTURE(small.step_error);
    CAPTURE(big.dense_error);
    CAPTURE(small.dense_error);
    REQUIRE(small.step_error > 1e-14);  // well above rounding
    REQUIRE(small.dense_error > 1e-14);
    const double step_ratio = big.step_error / small.step_error;
    const double dense_ratio = big.dense_error / small.dense_error;
    CHECK(step_ratio > 0.6 * 512);
    CHECK(step_ratio < 1.6 * 512);
    CHECK(dense_ratio > 0.6 * 256);
    CHECK(dense_ratio < 1.6 * 256);
}

}  // namespace

TEST_CASE("dop853: one step's error falls as h^9, the dense output's as h^8") {
    // The pendulum at 120 deg, against the closed form. A wrong weight among the stages drops
    // the order and these ratios with it (measured: 405 and 247).
    sim::pendulum_rhs sys;
    sys.w2 = 9.81;
    const sim::simple_exact ex(sys.w2, 120 * deg, 0.0);
    auto exact = [&](double t) { return ex.at(t)[0]; };
    const double h = 0.2;  // about a tenth of the period
    check_orders(step_of(sys, {120 * deg, 0.0}, exact, h), step_of(sys, {120 * deg, 0.0}, exact, h / 2));
}

TEST_CASE("dop853: polynomials are integrated exactly, by the step and by the dense output") {
    const double t0 = 0.3, h = 1.0;
    sim::dop853_dense<2, quadrature_rhs> st(quadrature_rhs{}, 1e300);
    st.initialize({std::pow(t0, 8), std::pow(t0, 7)}, t0, h);
    REQUIRE(st.do_step());
    const double t1 = t0 + h;
    CHECK(st.current_state()[0] == doctest::Approx(std::pow(t1, 8)).epsilon(1e-14));
    for (double th : {0.1, 0.37, 0.5, 0.81, 0.99}) {
        CAPTURE(th);
        const double t = t0 + th * h;
        std::array<double, 2> x{};
        st.calc_state(t, x);
        CHECK(x[1] == doctest::Approx(std::pow(t, 7)).epsilon(1e-14));
    }
}

TEST_CASE("dop853: the dense output's three evaluations are made only in steps holding samples") {
    sim::pendulum_rhs sys;
    sys.w2 = 9.81;
    auto integrate_to = [&](double t_end, bool sample_every_step, std::size_t& steps) {
        std::size_t evals = 0;
        sim::pendulum_rhs counted = sys;
        counted.count = &evals;
        sim::dop853_dense<2, sim::pendulum_rhs> st(counted, 1e-10);
        st.initialize({2.0, 0.0}, 0.0, 1e-3);
        steps = 0;
        std::array<double, 2> x{};
        while (st.current_time() < t_end) {
            REQUIRE(st.do_step());
            ++steps;
            if (sample_every_step) {
                st.calc_state(0.5 * (st.previous_time() + st.current_time()), x);
                st.calc_state(0.25 * (st.previous_time() + 3 * st.current_time()), x);
            }
        }
        return evals;
    };
    std::size_t steps_plain = 0, steps_sampled = 0;
    const std::size_t plain = integrate_to(10.0, false, steps_plain);
    const std::size_t sampled = integrate_to(10.0, true, steps_sampled);
    REQUIRE(steps_plain == steps_sampled);  // sampling does not change the steps
    CHECK(steps_plain > 30);
    CHECK(sampled - plain == 3 * steps_plain);
}
