// The energy above its minimum: the energy less its value at rest at the bottom, checked against
// that difference where it is not rounding, and against the harmonic limit where it is.
#include "helpers.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace kyvadlo;
using namespace kyvadlo::test;

TEST_CASE("energy above minimum: E(x) - E(rest) for every model, zero at rest and positive elsewhere") {
    for (const sim::model& m : {single(sim::model_kind::simple), single(sim::model_kind::damped, 0.3), single(sim::model_kind::linear),
                                double_pendulum(), double_pendulum(2, 0.5, 1, 0.7)}) {
        CAPTURE(sim::to_string(m.kind));
        const sim::state4 rest{0, 0, 0, 0};
        CHECK(sim::energy_above_minimum(m, rest) == 0);
        for (const sim::state4 x : {sim::state4{1.0, 0.5, -0.3, 0.2}, sim::state4{3.0, -2.0, 2.5, 1.0}, sim::state4{-0.2, 0, 0.1, 0}}) {
            const double want = sim::energy(m, x) - sim::energy(m, rest);
            CHECK(sim::energy_above_minimum(m, x) > 0);
            CHECK(sim::energy_above_minimum(m, x) == doctest::Approx(want).epsilon(1e-13));
        }
    }
}

TEST_CASE("energy above minimum: keeps its relative precision near the bottom (harmonic limit)") {
    const sim::model m = single(sim::model_kind::damped, 0.3);
    const double w2 = m.g / m.l;
    for (double a : {1e-3, 1e-6, 1e-9}) {
        // v²/2 + ω² (1 − cos φ) = v²/2 + ω² φ²/2 (1 − φ²/12 + ...): relative φ²/12 from the harmonic form.
        const sim::state4 x{a, a, 0, 0};
        const double harmonic = 0.5 * a * a + 0.5 * w2 * a * a;
        CHECK(std::fabs(sim::energy_above_minimum(m, x) / harmonic - 1) < a * a / 12 + 1e-15);
    }
    // The double pendulum's small oscillations: T + (m1 + m2) g l1 φ²/2 + m2 g l2 γ²/2 to relative O(φ²).
    const sim::model d = double_pendulum();
    const double a = 1e-7;
    const sim::state4 x{a, 0, -a, 0};
    const double harmonic = 0.5 * (d.m1 + d.m2) * d.g * d.l1 * a * a + 0.5 * d.m2 * d.g * d.l2 * a * a;
    CHECK(std::fabs(sim::energy_above_minimum(d, x) / harmonic - 1) < 1e-13);
}
