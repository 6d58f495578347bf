// Equilibria, Jacobians, eigenvalues and their classification, computed for each model.
#include "core/error.hpp"
#include "helpers.hpp"
#include "sim/stability.hpp"

#include <doctest/doctest.h>

using namespace kyvadlo;
using namespace kyvadlo::test;
using sim::model_kind;

namespace {
const sim::equilibrium& find(const std::vector<sim::equilibrium>& eqs, std::string_view prefix) {
    for (const auto& e : eqs)
        if (e.name.starts_with(prefix)) return e;
    throw std::runtime_error("no equilibrium " + std::string(prefix));
}
}  // namespace

TEST_CASE("stability: simple pendulum (thesis 4.11, 4.12)") {
    const auto m = single(model_kind::simple);
    const double w = m.omega();
    const auto eqs = sim::equilibria(m);
    REQUIRE(eqs.size() == 2);
    const auto& bottom = find(eqs, "bottom");
    CHECK(bottom.type == "centre");
    CHECK(bottom.stable);
    CHECK(bottom.jacobian[1][0] == doctest::Approx(-w * w));
    CHECK(std::fabs(bottom.eigenvalues[0].imag()) == doctest::Approx(w).epsilon(1e-14));
    CHECK(bottom.eigenvalues[0].real() == 0.0);
    const auto& top = find(eqs, "top");
    CHECK(top.type == "saddle");
    CHECK_FALSE(top.stable);
    CHECK(std::fabs(top.eigenvalues[0].real()) == doctest::Approx(w).epsilon(1e-14));
}

TEST_CASE("stability: damped pendulum (thesis 4.13) through every damping regime") {
    const double w = std::sqrt(9.8);
    struct expect {
        double c;
        const char* bottom;
    };
    for (const auto& e : {expect{0.3 * w, "stable focus"}, expect{2 * w * (1 - 1e-9), "stable focus"},
                          expect{2 * w, "stable degenerate node"}, expect{2 * w * (1 + 1e-9), "stable node"},
                          expect{100 * w, "stable node"}}) {
        CAPTURE(e.c);
        for (auto kind : {model_kind::damped, model_kind::linear_damped}) {
            const auto eqs = sim::equilibria(single(kind, e.c));
            CHECK(eqs[0].type == e.bottom);
            CHECK(eqs[0].stable);
        }
        const auto eqs = sim::equilibria(single(model_kind::damped, e.c));
        const auto& top = find(eqs, "top");
        CHECK(top.type == "saddle");
        // lambda = -c/2 +- sqrt(c^2 + 4 w^2)/2
        const double root = 0.5 * std::sqrt(e.c * e.c + 4 * w * w);
        CHECK(std::max(top.eigenvalues[0].real(), top.eigenvalues[1].real()) == doctest::Approx(-e.c / 2 + root).epsilon(1e-12));
        CHECK(std::min(top.eigenvalues[0].real(), top.eigenvalues[1].real()) == doctest::Approx(-e.c / 2 - root).epsilon(1e-12));
    }
}

TEST_CASE("stability: linear model, and the characteristic equation lambda^2 + w^2 = 0") {
    const auto m = single(model_kind::linear, 0.0, 4.0);
    const auto eqs = sim::equilibria(m);
    REQUIRE(eqs.size() == 1);
    CHECK(eqs[0].type == "centre");
    // Sec. 3.1 prints lambda^2 + w = 0; the eigenvalues are +-i w, not +-i sqrt(w).
    CHECK(std::fabs(eqs[0].eigenvalues[0].imag()) == doctest::Approx(m.omega()).epsilon(1e-14));
}

TEST_CASE("stability: the double pendulum's four equilibria") {
    for (auto m : {double_pendulum(), double_pendulum(1e-3, 1.0, 0.5, 2.0), double_pendulum(1e3, 1.0, 2.0, 0.5)}) {
        const auto eqs = sim::equilibria(m);
        REQUIRE(eqs.size() == 4);
        CHECK(find(eqs, "down-down").type == "centre");
        CHECK(find(eqs, "down-down").stable);
        CHECK(find(eqs, "down-up").type == "saddle-centre");
        CHECK(find(eqs, "up-down").type == "saddle-centre");
        CHECK(find(eqs, "up-up").type == "saddle-saddle");
        for (const auto& e : eqs) {
            REQUIRE(e.eigenvalues.size() == 4);
            // velocity rows of the Jacobian: d(accel)/d(velocity) = 0 at rest
            CHECK(e.jacobian[1][1] == 0.0);
            CHECK(e.jacobian[3][3] == 0.0);
        }
        // The down-down eigenvalues are the normal-mode frequencies.
        const auto& dd = find(eqs, "down-down");
        for (const auto& z : dd.eigenvalues) CHECK(std::fabs(z.real()) < 1e-12);
    }
}

TEST_CASE("stability: an attracting focus attracts forward in time, t >= 0 (the slip of Sec. 4.4)") {
    // Sec. 4.4's plain-words sentence says "for all t <= 0"; attraction is for t >= 0: the
    // distance to the focus shrinks as t grows (and grows as t runs backwards).
    const double w = std::sqrt(9.8);
    const auto m = single(model_kind::damped, 0.5 * w);
    const auto tr = run(m, {0.5, 0.0}, 20.0, 41, sim::method::dopri5, 1e-10, 0.0, false);
    auto energy_above_min = [&](const sim::state4& x) { return sim::energy(m, x) + m.g / m.l; };
    for (std::size_t i = 1; i < tr.x.size(); ++i)
        REQUIRE(energy_above_min(tr.x[i]) < energy_above_min(tr.x[i - 1]));
    CHECK(energy_above_min(tr.x.back()) < 1e-6 * energy_above_min(tr.x.front()));
}
