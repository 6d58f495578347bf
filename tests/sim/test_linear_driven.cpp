// The linear driven oscillator's closed form against its long-double integration, against the
// exact resonance and steady-state formulas, in every damping regime and at resonance.
#include "sim/linear_driven.hpp"
#include "sim/resonance.hpp"
#include "sim/simulate.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <vector>

using namespace kyvadlo;

namespace {

// w = 1 (l = g).
sim::model linear_driven(double c, double drive, double omega_drive, double psi) {
    sim::model m;
    m.kind = sim::model_kind::linear_driven;
    m.l = m.g = 9.8;
    m.c = c;
    m.drive = drive;
    m.omega_drive = omega_drive;
    m.drive_phase = psi;
    return m;
}

// The largest difference of phi and of dphi between the closed form and rkf78 in long double at
// tol 1e-17 (integrate_reference), over `t_end` seconds.
double worst_against_reference(const sim::model& m, const sim::initial_state& s, double t_end) {
    const auto times = sim::sample_times(t_end, 401);
    const auto ref = sim::integrate_reference(m, {s.phi0, s.dphi0, 0.0, 0.0}, times);
    const auto tr = sim::simulate(m, s, times, {.how = sim::method::exact});
    double worst = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i)
        for (std::size_t k = 0; k < 2; ++k) worst = std::fmax(worst, std::fabs(tr.x[i][k] - ref[i][k]));
    return worst;
}

}  // namespace

TEST_CASE("linear-driven: the closed form equals the long-double integration to 1e-12 in every damping regime") {
    const sim::initial_state s{0.3, -0.2};
    // Under-damped, critically damped (c = 2w), over-damped, over about 32 periods of w.
    for (const double c : {0.0, 0.5, 2.0, 5.0}) {
        CAPTURE(c);
        CHECK(worst_against_reference(linear_driven(c, 1.2, 2.0 / 3.0, 0.7), s, 200.0) < 1e-12);
    }
}

TEST_CASE("linear-driven: at resonance (c = 0, W = w) the closed form is A t sin(wt) / 2w, and equals the integration") {
    const auto m = linear_driven(0.0, 0.01, 1.0, 0.0);
    const sim::initial_state s{0.0, 0.0};
    // From rest with psi = 0 the motion is the secular term alone: phi = A t sin(t) / 2 (w = 1),
    // 1 rad at t = 200 s.
    const auto times = sim::sample_times(200.0, 401);
    const auto tr = sim::simulate(m, s, times, {.how = sim::method::exact});
    double worst = 0.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double t = times[i];
        worst = std::fmax(worst, std::fabs(tr.x[i][0] - 0.005 * t * std::sin(t)));
        worst = std::fmax(worst, std::fabs(tr.x[i][1] - 0.005 * (std::sin(t) + t * std::cos(t))));
    }
    CHECK(worst < 1e-13);
    CHECK(worst_against_reference(m, {0.3, -0.2}, 200.0) < 1e-12);
    CHECK(worst_against_reference(linear_driven(0.0, 0.01, 1.0, 0.7), {0.3, -0.2}, 200.0) < 1e-12);
}

TEST_CASE("linear-driven: near resonance (W = w (1 +- 1e-9), c = 1e-12) it equals the integration and the resonant limit") {
    for (const double detune : {1.0 - 1e-9, 1.0 + 1e-9}) {
        CAPTURE(detune);
        const auto m = linear_driven(1e-12, 0.01, detune, 0.0);
        CHECK(worst_against_reference(m, {0.3, -0.2}, 200.0) < 1e-12);
        // From rest it differs from the resonant secular term by O((W - w) t) of it: below 1e-6.
        const auto p = sim::make_linear_drive(m);
        for (const double t : {50.0, 123.4, 200.0}) {
            const auto x = sim::linear_driven_exact(p, 0.0, 0.0, t);
            CHECK(std::fabs(x[0] - 0.005 * t * std::sin(t)) < 1e-6);
        }
    }
}

TEST_CASE("linear-driven: after the transient the motion is the steady state A/|w^2 - W^2 + i c W| cos(Wt + psi - delta)") {
    const double c = 0.5, a = 1.2, wd = 2.0 / 3.0, psi = 0.7;
    const auto p = sim::make_linear_drive(linear_driven(c, a, wd, psi));
    const std::complex<double> response = 1.0 / std::complex<double>(1.0 - wd * wd, c * wd);
    // e^{-c t / 2} at t = 200 s is e^{-50}: the transient is far below rounding.
    for (const double t : {200.0, 201.5, 230.0}) {
        const auto x = sim::linear_driven_exact(p, 0.3, -0.2, t);
        const std::complex<double> z = a * response * std::polar(1.0, wd * t + psi);
        CHECK(std::fabs(x[0] - z.real()) < 1e-13);
        CHECK(std::fabs(x[1] - (std::complex<double>(0.0, wd) * z).real()) < 1e-13);
    }
}

TEST_CASE("linear-driven: the exact run's drive work and damping loss balance its energy") {
    for (const double c : {0.5, 2.0, 5.0}) {
        CAPTURE(c);
        const auto m = linear_driven(c, 1.2, 2.0 / 3.0, 0.7);
        const auto times = sim::sample_times(60.0, 121);
        const auto tr = sim::simulate(m, {0.3, -0.2}, times, {.how = sim::method::exact});
        CHECK(tr.used == sim::method::exact);
        const double e0 = sim::energy(m, tr.x.front());
        for (const auto& x : tr.x) CHECK(std::fabs(sim::energy(m, x) - e0 - (x[2] - x[3])) < 1e-12);
        // and the work and loss equal the integrated ones
        const auto ref = sim::integrate_reference(m, {0.3, -0.2, 0.0, 0.0}, times);
        CHECK(std::fabs(tr.x.back()[2] - ref.back()[2]) < 1e-12);
        CHECK(std::fabs(tr.x.back()[3] - ref.back()[3]) < 1e-12);
    }
}

TEST_CASE("linear-driven: exact is its automatic method; rosenbrock4 and symplectic are refused") {
    const auto m = linear_driven(0.5, 1.2, 2.0 / 3.0, 0.0);
    CHECK(sim::resolved_method(m, sim::method::automatic, 1e-10) == sim::method::exact);
    const auto times = sim::sample_times(1.0, 3);
    CHECK_THROWS(sim::simulate(m, {0.1, 0.0}, times, {.how = sim::method::rosenbrock4}));
    CHECK_THROWS(sim::simulate(m, {0.1, 0.0}, times, {.how = sim::method::symplectic}));
    CHECK_NOTHROW(sim::simulate(m, {0.1, 0.0}, times, {.how = sim::method::dop853}));
    // The nonlinear driven model has no closed form.
    auto nonlinear = m;
    nonlinear.kind = sim::model_kind::driven;
    CHECK_THROWS(sim::simulate(nonlinear, {0.1, 0.0}, times, {.how = sim::method::exact}));
}

TEST_CASE("resonance: the pendulum's measured amplitude tends to the linear steady state as the drive weakens, and its peak bends below w") {
    auto m = linear_driven(0.1, 1e-3, 1.0, 0.0);
    m.kind = sim::model_kind::driven;
    // At the swing a (1e-2 rad at most) the sine's cubic term lowers the natural frequency by
    // about a^2/16 (5e-6), which moves the amplitude by that times the curve's slope
    // |d ln amp / d ln W| (at most about 9 here): a relative 5e-5 at most (4.4e-5 at W = 0.97).
    // The transient (e^{-0.05 t}) is below e^-60 after 200 drive periods at these frequencies.
    for (const double w : {0.8, 0.97, 1.0, 1.1}) {
        CAPTURE(w);
        const double lin = sim::linear_steady_amplitude(m, w);
        CHECK(std::fabs(sim::measured_amplitude(m, w, 200, 10, 1e-12) - lin) < 1e-4 * lin);
    }
    // The exact formula at resonance: A / (c w).
    CHECK(std::fabs(sim::linear_steady_amplitude(m, 1.0) - 1e-2) < 1e-17);
    // At A = 0.06 the swing near resonance is about 0.6 rad: the pendulum responds more at
    // W = 0.975 than at w, the linear oscillator less.
    m.drive = 0.06;
    CHECK(sim::measured_amplitude(m, 0.975, 200, 20, 1e-10) > sim::measured_amplitude(m, 1.0, 200, 20, 1e-10));
    CHECK(sim::linear_steady_amplitude(m, 0.975) < sim::linear_steady_amplitude(m, 1.0));
}
