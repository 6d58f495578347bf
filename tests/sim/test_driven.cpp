// The driven damped pendulum: its methods, its energy balance, and the period-doubling route
// to chaos at Baker and Gollub's parameters.
#include "core/error.hpp"
#include "sim/driven.hpp"
#include "sim/simulate.hpp"
#include "helpers.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

using namespace kyvadlo;

namespace {

using test::baker_gollub;  // Baker and Gollub's parameters (helpers.hpp)

// Points closer than this repeat (rad, rad/s): the integration's error after 364 drive periods
// on a periodic attractor is far smaller (the attractor contracts errors), while the closest
// return of a chaotic orbit among 64 points is far larger.
constexpr double same_point = 1e-6;

}  // namespace

TEST_CASE("driven: the methods that take a time-dependent equation agree with the long-double reference") {
    const auto m = baker_gollub(1.15);
    const sim::initial_state s{0.2, 0.0};
    const auto times = sim::sample_times(40.0, 41);
    const auto ref = sim::integrate_reference(m, {0.2, 0.0, 0.0, 0.0}, times);
    for (const auto how : {sim::method::dopri5, sim::method::dop853, sim::method::rkf78, sim::method::bulirsch_stoer,
                           sim::method::rk4}) {
        CAPTURE(sim::to_string(how));
        sim::integrate_options o;
        o.how = how;
        o.tol = 1e-11;
        o.step = 1e-3;
        const auto tr = sim::simulate(m, s, times, o);
        double err = 0.0;
        for (std::size_t i = 0; i < times.size(); ++i)
            for (std::size_t k = 0; k < 4; ++k) err = std::fmax(err, std::fabs(tr.x[i][k] - ref[i][k]));
        CHECK(err < 1e-7);
        // The estimate is of the error's size: not more than 100 times off either way.
        CHECK(err <= 100.0 * tr.error_estimate + 1e-12);
    }
}

TEST_CASE("driven: exact, rosenbrock4 and symplectic are refused with a reason") {
    const auto m = baker_gollub(1.0);
    const auto times = sim::sample_times(1.0, 2);
    for (const auto how : {sim::method::exact, sim::method::rosenbrock4, sim::method::symplectic}) {
        sim::integrate_options o;
        o.how = how;
        CAPTURE(sim::to_string(how));
        CHECK_THROWS_AS(sim::simulate(m, {}, times, o), value_error);
    }
    sim::integrate_options o;
    CHECK(sim::resolved_method(m, o.how, 1e-10) == sim::method::dop853);
    CHECK(sim::resolved_method(m, o.how, 1e-6) == sim::method::dopri5);
}

namespace {
// The largest |E(t) - E(0) - (W_d - D)| over a trajectory, and the largest |W_d|.
std::pair<double, double> balance(const sim::trajectory& tr) {
    const double e0 = sim::energy(tr.m, tr.x[0]);
    double worst = 0.0, work = 0.0;
    for (const auto& x : tr.x) {
        worst = std::fmax(worst, std::fabs(sim::energy(tr.m, x) - e0 - (x[2] - x[3])));
        work = std::fmax(work, std::fabs(x[2]));
    }
    return {worst, work};
}
}  // namespace

TEST_CASE("driven: the energy's change is the drive's work less the damping's loss, within the estimates") {
    const auto times = sim::sample_times(200.0, 401);
    // On a periodic attractor the estimates are small, and the balance holds within them.
    const auto tr = sim::simulate(baker_gollub(0.9), {0.5, -0.3}, times, {});
    const auto [worst, work] = balance(tr);
    const double allowed = tr.energy_error + tr.component_error[2] + tr.component_error[3];
    MESSAGE("energy balance at A = 0.9: largest residual ", worst, " against the estimates' sum ", allowed, " (work up to ",
            work, ")");
    CHECK(work > 10.0);  // the drive does work: the check is not of zeros
    CHECK(worst <= allowed);
    CHECK(allowed < 1e-6);
    // In chaos the estimates grow with the orbit's divergence (the computed orbit is a nearby
    // one), but the balance is the computed orbit's own: its residual is that of the local
    // errors, each step's within tol.
    const auto chaos = sim::simulate(baker_gollub(1.2), {0.5, -0.3}, times, {});
    const auto [residual, work_c] = balance(chaos);
    MESSAGE("energy balance at A = 1.2: largest residual ", residual, " after ", chaos.steps, " steps at tol ", chaos.tol);
    CHECK(work_c > 10.0);
    CHECK(residual <= double(chaos.steps) * chaos.tol);
}

TEST_CASE("driven: with no drive it is the damped pendulum") {
    auto m = baker_gollub(0.0);
    auto d = m;
    d.kind = sim::model_kind::damped;
    d.omega_drive = 1.0;
    const auto times = sim::sample_times(30.0, 31);
    const auto a = sim::integrate_reference(m, {2.0, 0.5, 0, 0}, times);
    const auto b = sim::integrate_reference(d, {2.0, 0.5, 0, 0}, times);
    for (std::size_t i = 0; i < times.size(); ++i) {
        CHECK(a[i][0] == doctest::Approx(b[i][0]).epsilon(1e-13));
        CHECK(a[i][1] == doctest::Approx(b[i][1]).epsilon(1e-13));
    }
}

TEST_CASE("driven: a period of the stroboscopic orbit is found exactly where the points repeat") {
    std::vector<sim::state2> p;
    for (int k = 0; k < 40; ++k) p.push_back({k % 4 == 3 ? 3.1 : 0.1 * (k % 4), 1.0});
    CHECK(sim::stroboscopic_period(p, 8, 1e-9) == 4);
    p[30][1] += 1e-6;  // one point off: no period
    CHECK(sim::stroboscopic_period(p, 8, 1e-9) == 0);
    // Angles a turn apart are the same point.
    std::vector<sim::state2> q{{3.14159, 0.0}, {-3.14159, 0.0}};
    CHECK(sim::stroboscopic_period(q, 1, 1e-4) == 1);
    CHECK(sim::wrap_angle(std::numbers::pi) == doctest::Approx(-std::numbers::pi));
    CHECK(sim::wrap_angle(7.0) == doctest::Approx(7.0 - 2 * std::numbers::pi));
}

// Baker and Gollub (fig. 3.3 and 3.5; also their table of q = 2 results): after the transient,
// period 1 at A = 0.9, 2 at 1.07, chaos at 1.15, period 1 at 1.35, 2 at 1.45, 4 at 1.47 and
// chaos at 1.50. Two methods at two tolerances (dop853 at 1e-11, rkf78 at 1e-12) must find the
// same period, and on the periodic orbits the same points; chaos is also a positive exponent.
TEST_CASE("driven: Baker and Gollub's route to chaos") {
    struct claim {
        double a;
        int period;  // 0: chaotic
    };
    for (const claim c : {claim{0.9, 1}, claim{1.07, 2}, claim{1.15, 0}, claim{1.35, 1}, claim{1.45, 2}, claim{1.47, 4},
                          claim{1.50, 0}}) {
        CAPTURE(c.a);
        const auto m = baker_gollub(c.a);
        sim::stroboscope_options o;
        o.tol = 1e-11;
        const auto p = sim::stroboscope(m, {}, o);
        o.how = sim::method::rkf78;
        o.tol = 1e-12;
        const auto q = sim::stroboscope(m, {}, o);
        const int period = sim::stroboscopic_period(p, 16, same_point);
        CHECK(period == c.period);
        CHECK(sim::stroboscopic_period(q, 16, same_point) == c.period);
        const auto ly = sim::driven_lyapunov(m, {}, 300, 400, 1e-11);
        MESSAGE("A = ", c.a, ": period ", period, ", lambda ", ly.lambda, " 1/s (halves ", ly.first_half, ", ",
                ly.second_half, ")");
        if (c.period > 0) {
            for (std::size_t k = 0; k < p.size(); ++k) {
                CHECK(std::fabs(p[k][0] - q[k][0]) < same_point);
                CHECK(std::fabs(p[k][1] - q[k][1]) < same_point);
            }
            CHECK(ly.lambda < -0.01);
            // The exponents sum to the flow's divergence, -c (Liouville), whatever the orbit; on
            // the period-1 orbits the cycle's multipliers are a complex pair, so both are -c/2.
            if (c.period == 1) CHECK(ly.lambda == doctest::Approx(-0.25).epsilon(1e-3));
        } else {
            // Far from repeating at any q: no tolerance near 1e-6 could call it periodic.
            double closest = 1e300;
            for (int r = 1; r <= 16; ++r) closest = std::fmin(closest, sim::return_distance(p, r));
            MESSAGE("A = ", c.a, ": the smallest return distance for q <= 16 is ", closest);
            CHECK(closest > 1e-2);
            CHECK(ly.lambda > 0.05);
            CHECK(ly.first_half > 0.0);
            CHECK(ly.second_half > 0.0);
        }
    }
}

namespace {
// The stroboscopic period at drive A after `transient` drive periods (0: none up to 32).
int period_at(double a, int transient) {
    sim::stroboscope_options o;
    o.transient = transient;
    o.tol = 1e-10;
    const auto p = sim::stroboscope(baker_gollub(a), {}, o);
    return sim::stroboscopic_period(p, 32, same_point);
}
// Bisection for the drive where period q doubles, within [lo, hi] (period q at lo, 2q at hi),
// to a width of 1e-7.
double doubling_point(int q, double lo, double hi, int transient) {
    REQUIRE(period_at(lo, transient) == q);
    REQUIRE(period_at(hi, transient) == 2 * q);
    while (hi - lo > 1e-7) {
        const double mid = 0.5 * (lo + hi);
        (period_at(mid, transient) == q ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

// Feigenbaum's delta: the ratios of successive intervals between period doublings tend to
// 4.669... (M. J. Feigenbaum, J. Stat. Phys. 19, 25 (1978)). The cascade from A = 1.42 to 1.478
// at Baker and Gollub's parameters: the first ratios are far from it, the later ones close.
// Near a doubling the orbit settles slowly (its multiplier tends to -1), so each point is found
// after 20000 drive periods; the remaining uncertainty, about 1e-5 in A from the settling, is a
// few per cent of the last interval (2.5e-4), and sets the tolerance.
TEST_CASE("driven: the period doublings approach Feigenbaum's ratio") {
    const int transient = 20000;
    const double a2 = doubling_point(2, 1.455, 1.462, transient);   // 2 -> 4
    const double a3 = doubling_point(4, 1.475, 1.4770, transient);  // 4 -> 8
    const double a4 = doubling_point(8, 1.4770, 1.4776, transient);  // 8 -> 16
    const double a5 = doubling_point(16, 1.4776, 1.47778, transient);  // 16 -> 32
    const double early = (a3 - a2) / (a4 - a3), late = (a4 - a3) / (a5 - a4);
    MESSAGE("doublings at A = ", a2, ", ", a3, ", ", a4, ", ", a5, ": ratios ", early, ", ", late);
    CHECK(late == doctest::Approx(4.669201609).epsilon(0.06));
    CHECK(std::fabs(late - 4.669201609) < std::fabs(early - 4.669201609));
}

// Two attractors coexist at A = 1.35: rotations locked to the drive, a turn a drive period
// either way; at A = 0.9 the one attractor oscillates. The drift, which colours the basins,
// tells them apart to within the settling of 100 drive periods.
TEST_CASE("driven: the drift is a whole number of turns on the rotating attractors, 0 on an oscillating one") {
    sim::stroboscope_options o;
    o.transient = 100;
    o.points = 9;
    int up = 0, down = 0;
    for (const double v0 : {-2.5, -1.5, -0.5, 0.5, 1.5, 2.5}) {
        const double d = sim::drift(baker_gollub(1.35), {0.0, v0}, o);
        CAPTURE(v0);
        CHECK(std::fabs(std::fabs(d) - 1.0) < 1e-9);
        (d > 0 ? up : down) += 1;
    }
    CHECK(up > 0);
    CHECK(down > 0);
    CHECK(std::fabs(sim::drift(baker_gollub(0.9), {1.0, 0.0}, o)) < 1e-9);
    o.points = 1;
    CHECK_THROWS_AS(sim::drift(baker_gollub(0.9), {}, o), value_error);
}
