#include "sim/dopri5.hpp"
#include "sim/integrate.hpp"
#include "sim/models.hpp"
#include "sim/simulate.hpp"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 on odeint's steppers
#endif
#include <boost/numeric/odeint.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace kyvadlo;
namespace odeint = boost::numeric::odeint;

namespace {

// Both integrators over [0, t_end]: every step's end time and state must be the same double, the
// evaluation count the same, and every sample (11 a step, inside it) odeint's to rounding,
// relative to the state's size. The bound is odeint's own rounding: its evaluation of the
// interpolant (constants such as 2558722523 - 31403016 theta, then divided) was measured 1e-14
// off the exact polynomial of its stages, where ours stays within about 1e-16.
template <std::size_t N, class Sys>
void same_as_odeint(Sys sys, const std::array<double, N>& x0, double tol, double t_end) {
    std::size_t ours_evals = 0, theirs_evals = 0;
    Sys ours_sys = sys, theirs_sys = sys;
    ours_sys.count = &ours_evals;
    theirs_sys.count = &theirs_evals;
    sim::dopri5_dense<N, Sys> ours(ours_sys, tol);
    auto theirs = odeint::make_dense_output(tol, 0.0, odeint::runge_kutta_dopri5<std::array<double, N>>());
    ours.initialize(x0, 0.0, 1e-3);
    theirs.initialize(x0, 0.0, 1e-3);
    std::size_t steps = 0, time_differs = 0;
    double worst = 0.0;
    while (ours.current_time() < t_end) {
        REQUIRE(ours.do_step());
        const auto [t_old, t_new] = theirs.do_step(theirs_sys);
        ++steps;
        if (ours.current_time() != t_new || ours.previous_time() != t_old) ++time_differs;
        for (int j = 1; j <= 11; ++j) {
            const double t = t_old + (t_new - t_old) * j / 12.0;
            std::array<double, N> a{}, b{};
            ours.calc_state(t, a);
            theirs.calc_state(t, b);
            for (std::size_t i = 0; i < N; ++i)
                worst = std::fmax(worst, std::fabs(a[i] - b[i]) / (1.0 + std::fabs(b[i])));
        }
    }
    CAPTURE(steps);
    CHECK(steps > 20);
    CHECK(time_differs == 0);
    CHECK(ours_evals == theirs_evals);
    CHECK(worst < 1e-13);
    const auto& xo = ours.current_state();
    const auto& xt = theirs.current_state();
    for (std::size_t i = 0; i < N; ++i) CHECK(xo[i] == xt[i]);
}

}  // namespace

TEST_CASE("dopri5: the same steps as odeint's dense-output dopri5, bit for bit, and its samples to rounding") {
    sim::pendulum_rhs damped;
    damped.w2 = 9.8;
    damped.c = 6.26;  // twice w: critically damped
    same_as_odeint<2>(damped, {1.5, 0.0}, 1e-6, 20.0);
    sim::pendulum_rhs swinging;
    swinging.w2 = 9.8;
    same_as_odeint<2>(swinging, {3.1, 0.0}, 1e-10, 30.0);
    sim::double_rhs chaotic;
    same_as_odeint<4>(chaotic, {2.0, 0.0, -0.5, 0.0}, 1e-8, 10.0);
    sim::linear_rhs stiff;
    stiff.w2 = 9.8;
    stiff.c = 62.6;  // 20 w
    same_as_odeint<2>(stiff, {1.0, 0.0}, 1e-12, 5.0);
}

TEST_CASE("dense_run: piece after piece, the states of one integration over all the times, bit for bit") {
    sim::model damped;
    damped.kind = sim::model_kind::damped;
    damped.c = 0.4;
    sim::model dbl;
    dbl.kind = sim::model_kind::double_pendulum;
    for (const auto& [m, x0] : {std::pair{damped, sim::state4{2.5, 1.0, 0, 0}}, std::pair{dbl, sim::state4{2.0, 0, -0.5, 0}}})
    for (const auto how : {sim::method::dopri5, sim::method::dop853, sim::method::rosenbrock4}) {
        const bool is_double = m.is_double();  // CAPTURE cannot take a structured binding (clang)
        if (is_double && how == sim::method::rosenbrock4) continue;  // single pendulum only
        CAPTURE(sim::to_string(how));
        CAPTURE(is_double);
        std::vector<double> times;
        for (int k = 0; k < 400; ++k) times.push_back(k / 60.0);  // rounded like frame times
        sim::integrate_options o;
        o.how = how;
        o.tol = 1e-9;
        o.estimate_error = false;
        const auto whole = sim::simulate(m, {x0[0], x0[1], x0[2], x0[3]}, times, o);
        sim::dense_run run(m, how, x0, o.tol, o.max_steps);
        std::vector<sim::state4> pieces(times.size());
        // Pieces of 1, 7 and 13 frames, and one ending exactly where another begins.
        std::size_t at = 0;
        for (std::size_t len : {1, 7, 13, 13, 1, 100, 265}) {
            run.sample(std::span(times).subspan(at, len), std::span(pieces).subspan(at, len));
            at += len;
        }
        REQUIRE(at == times.size());
        std::size_t differ = 0;
        for (std::size_t k = 0; k < times.size(); ++k)
            if (pieces[k] != whole.x[k]) ++differ;
        CHECK(differ == 0);
        CHECK(run.rhs_evals() == whole.rhs_evals);
        CHECK(run.steps() == whole.steps);
    }
}
