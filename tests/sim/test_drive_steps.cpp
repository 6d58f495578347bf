// A drive turned in steps: without steps the stroboscope's own integration, across a step the
// motion carried on from its state, and its states the same whichever other times are asked for.
#include "core/error.hpp"
#include "sim/drive_steps.hpp"
#include "sim/driven.hpp"
#include "helpers.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

using namespace kyvadlo;

namespace {
// Baker and Gollub's parameters (w = 1, c = 0.5, W = 2/3).
sim::model driven(double a) { return test::baker_gollub(a); }
constexpr double tol = 1e-10;
double distance(const sim::state2& a, const sim::state2& b) { return std::max(std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1])); }
}  // namespace

TEST_CASE("drive steps: none is the stroboscope's integration, bit for bit") {
    const auto m = driven(1.2);
    sim::stroboscope_options o;
    o.transient = 0;
    o.points = 41;
    o.tol = tol;
    const auto fresh = sim::stroboscope(m, {0.3, 0.0}, o);
    const auto stepped = sim::stepped_stroboscope(m, {}, {0.3, 0.0}, 40, tol);
    REQUIRE(stepped.size() == fresh.size());
    for (std::size_t n = 0; n < fresh.size(); ++n) {
        CHECK(sim::wrap_angle(stepped[n][0]) == fresh[n][0]);
        CHECK(stepped[n][1] == fresh[n][1]);
    }
}

TEST_CASE("drive steps: after a step the motion goes on from its state with the new amplitude") {
    const auto m = driven(1.35);
    const std::vector<sim::drive_step> steps{{20, 1.45}};
    const auto stepped = sim::stepped_stroboscope(m, steps, {0.0, 0.0}, 40, tol);
    // Before the step: the unstepped motion, bit for bit (the same integration up to period 20).
    const auto before = sim::stepped_stroboscope(m, {}, {0.0, 0.0}, 19, tol);
    for (std::size_t n = 0; n < before.size(); ++n) CHECK(distance(stepped[n], before[n]) == 0.0);
    // After it: a fresh motion at 1.45 from the state at period 20 (its clock starting there,
    // where the drive's phase is the model's again); the times differ only by rounding.
    const auto after = sim::stepped_stroboscope(driven(1.45), {}, stepped[20], 20, tol);
    for (std::size_t n = 0; n <= 20; ++n) CHECK(distance(stepped[20 + n], after[n]) < 1e-11);
    // A step to the amplitude already in force only restarts the integration: on the period-1
    // attractor (which contracts errors) the motions agree to about the tolerance.
    const auto same = sim::stepped_stroboscope(m, std::vector<sim::drive_step>{{20, 1.35}}, {0.0, 0.0}, 40, tol);
    const auto plain = sim::stepped_stroboscope(m, {}, {0.0, 0.0}, 40, tol);
    for (std::size_t n = 0; n <= 40; ++n) CHECK(distance(same[n], plain[n]) < 1e-8);
    CHECK(sim::step_in_period(steps, 19) == 0);
    CHECK(sim::step_in_period(steps, 20) == 1);
    CHECK(sim::drive_in_period(m, steps, 19) == 1.35);
    CHECK(sim::drive_in_period(m, steps, 20) == 1.45);
}

TEST_CASE("drive steps: a state does not depend on the other times asked for") {
    // An animation's frames and its stroboscope's points are asked for apart: dense output with
    // free steps gives the same states at the times both ask for.
    const auto m = driven(1.5);
    const std::vector<sim::drive_step> steps{{5, 1.07}, {9, 1.5}};
    const double period = 2.0 * std::numbers::pi / m.omega_drive;
    const auto strobe = sim::stepped_stroboscope(m, steps, {0.1, 0.0}, 12, tol);
    std::vector<double> times;
    for (int k = 0; k <= 12 * 7; ++k) times.push_back(period * k / 7.0);
    for (int n = 0; n <= 12; ++n) times[std::size_t(7 * n)] = double(n) * period;  // the stroboscope's times exactly
    const auto frames = sim::stepped_drive_states(m, steps, {0.1, 0.0}, times, tol);
    for (std::size_t n = 0; n <= 12; ++n) CHECK(distance(frames[7 * n], strobe[n]) == 0.0);
}

TEST_CASE("drive steps: refused out of order, on a model without a drive, or with a bad amplitude") {
    CHECK_THROWS_AS(sim::validate_drive_steps(driven(1), std::vector<sim::drive_step>{{10, 1.2}, {10, 1.3}}), value_error);
    CHECK_THROWS_AS(sim::validate_drive_steps(driven(1), std::vector<sim::drive_step>{{0, 1.2}}), value_error);
    CHECK_THROWS_AS(sim::validate_drive_steps(driven(1), std::vector<sim::drive_step>{{3, -1.0}}), value_error);
    sim::model simple;
    CHECK_THROWS_AS(sim::validate_drive_steps(simple, std::vector<sim::drive_step>{{3, 1.0}}), value_error);
    CHECK_NOTHROW(sim::validate_drive_steps(simple, {}));
}
