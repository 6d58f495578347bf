// Equilibria, Jacobians, eigenvalues and their classification, computed for each model.
#include "core/error.hpp"
#include "helpers.hpp"
#include "sim/stability.hpp"

#include <boost/multiprecision/cpp_bin_float.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <complex>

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

namespace {

// The pendulum's roots of lambda^2 + c lambda + w^2 cos(phi*) = 0 (cos = +1 at the bottom, -1 at
// the top), in long double: distinct real roots as c/2 (-1 -+ sqrt(1 - 4 w^2 cos / c^2)) with the
// smaller in magnitude as the product over the larger; a complex pair as -c/2 +- i w sqrt(1 - c^2/(4 w^2)).
struct roots {
    std::complex<long double> a, b;  // a: the larger real part (or +i)
};
roots pendulum_roots(long double c, long double w2, long double cosine) {
    const long double q = w2 * cosine;
    if (cosine > 0 && c * c < 4 * w2) {
        const long double w = std::sqrt(w2);
        const long double im = w * std::sqrt(1 - (c / (2 * w)) * (c / (2 * w)));
        return {{-c / 2, im}, {-c / 2, -im}};
    }
    const long double big = -c / 2 - std::sqrt(c * c / 4 - q);  // the more negative root
    const long double other = q / big;
    return {{std::max(other, big), 0}, {std::min(other, big), 0}};
}

// |z - ref| within `rel` of |ref|, in both parts.
bool close(std::complex<double> z, std::complex<long double> ref, double rel) {
    const long double scale = std::abs(ref);
    return std::fabs(z.real() - double(ref.real())) <= rel * double(scale) + 1e-300 &&
           std::fabs(z.imag() - double(ref.imag())) <= rel * double(scale) + 1e-300;
}

}  // namespace

TEST_CASE("stability: strong damping, l = 1e6 m, c = 1e4/s: the bottom is a stable node") {
    const auto eqs = sim::equilibria(single(model_kind::damped, 1e4, 1e6));
    const auto& bottom = find(eqs, "bottom");
    CHECK(bottom.type == "stable node");
    CHECK(bottom.stable);
    // lambda = -9.8e-10 (the slow decay) and -1e4 + 9.8e-10.
    CHECK(bottom.eigenvalues[0].real() == doctest::Approx(-9.8e-6 / (1e4 - 9.8e-10)).epsilon(1e-14));
    CHECK(bottom.eigenvalues[1].real() == doctest::Approx(-1e4 + 9.8e-10).epsilon(1e-15));
    CHECK(find(eqs, "top").type == "saddle");
}

TEST_CASE("stability: c = 1e8/s, g = 9.8: a stable node and a saddle, eigenvalues to 1e-14") {
    const auto eqs = sim::equilibria(single(model_kind::damped, 1e8));
    CHECK(find(eqs, "bottom").type == "stable node");
    const auto& top = find(eqs, "top");
    CHECK(top.type == "saddle");
    CHECK_FALSE(top.stable);
    // lambda^2 + 1e8 lambda - 9.8 = 0: 9.8/(1e8 + ...) > 0 and about -1e8.
    const long double big = -0.5e8L - std::sqrt(0.25e16L + 9.8L);
    CHECK(top.eigenvalues[0].real() == doctest::Approx(double(-9.8L / big)).epsilon(1e-14));
    CHECK(top.eigenvalues[1].real() == doctest::Approx(double(big)).epsilon(1e-15));
}

TEST_CASE("stability: g = 1, c = 1e-13/s: a stable focus, -5e-14 +- i") {
    const auto eqs = sim::equilibria(single(model_kind::damped, 1e-13, 1.0, 1.0));
    const auto& bottom = find(eqs, "bottom");
    CHECK(bottom.type == "stable focus");
    CHECK(bottom.stable);
    CHECK(bottom.eigenvalues[0].real() == doctest::Approx(-5e-14).epsilon(1e-15));
    CHECK(bottom.eigenvalues[0].imag() == doctest::Approx(1.0).epsilon(1e-15));
    // Undamped, the same pendulum is a centre.
    CHECK(find(sim::equilibria(single(model_kind::simple, 0.0, 1.0, 1.0)), "bottom").type == "centre");
}

TEST_CASE("stability: a sweep of c from 1e-15 w to 1e9 w over g and l, every class and root") {
    for (double g : {1e-3, 1.0, 9.8, 1e3}) {
        for (double l : {1e-3, 1.0, 1e6}) {
            const double w = std::sqrt(g / l);
            for (double f = 1e-15; f <= 1e9; f *= std::sqrt(10.0)) {
                for (double factor : {f, 2.0}) {  // 2.0: critical damping, c = 2w
                    const double c = factor * w;
                    CAPTURE(g);
                    CAPTURE(l);
                    CAPTURE(c);
                    for (auto kind : {model_kind::damped, model_kind::linear_damped}) {
                        const auto eqs = sim::equilibria(single(kind, c, l, g));
                        const auto& bottom = eqs[0];
                        const char* expected = factor == 2.0 ? "stable degenerate node"
                                               : factor < 2.0 ? "stable focus"
                                                              : "stable node";
                        CHECK(bottom.type == expected);
                        CHECK(bottom.stable);
                        if (factor != 2.0) {  // a double root is known only to sqrt(eps)
                            const auto r = pendulum_roots(c, static_cast<long double>(g) / l, 1);
                            CHECK(close(bottom.eigenvalues[0], r.a, 1e-12));
                            CHECK(close(bottom.eigenvalues[1], r.b, 1e-12));
                        }
                        if (kind == model_kind::damped) {
                            const auto& top = eqs[1];
                            CHECK(top.type == "saddle");
                            const auto r = pendulum_roots(c, static_cast<long double>(g) / l, -1);
                            CHECK(close(top.eigenvalues[0], r.a, 1e-12));
                            CHECK(close(top.eigenvalues[1], r.b, 1e-12));
                        }
                    }
                }
            }
        }
    }
}

TEST_CASE("stability: the double pendulum's eigenvalues to a few ulp, whatever the mass ratio") {
    using big = boost::multiprecision::cpp_bin_float_50;
    for (auto m : {double_pendulum(), double_pendulum(1e-3, 1e3), double_pendulum(1e3, 1e-3),
                   double_pendulum(1e-3, 1e3, 0.5, 2.0), double_pendulum(0.3, 3.0, 1.0, 1.0)}) {
        CAPTURE(m.m1);
        CAPTURE(m.m2);
        const auto eqs = sim::equilibria(m);
        for (const auto& e : eqs) {
            CAPTURE(e.name);
            // det(K - W^2 M) = 0 in 50 digits, M and K at rest from the energy's own expressions:
            // T = (m1+m2) l1^2 phi'^2/2 + m2 l1 l2 cos(phi-gamma) phi' gamma' + m2 l2^2 gamma'^2/2,
            // V = -(m1+m2) g l1 cos phi - m2 g l2 cos gamma.
            const big cp = std::cos(e.state[0]), cg = std::cos(e.state[2]);
            const big m1 = m.m1, m2 = m.m2, l1 = m.l1, l2 = m.l2, g = m.g;
            const big M11 = (m1 + m2) * l1 * l1, M12 = m2 * l1 * l2 * cp * cg, M22 = m2 * l2 * l2;
            const big K1 = (m1 + m2) * g * l1 * cp, K2 = m2 * g * l2 * cg;
            const big A = M11 * M22 - M12 * M12, B = -(K1 * M22 + K2 * M11), C = K1 * K2;
            const big D = boost::multiprecision::sqrt(B * B - 4 * A * C);
            std::vector<double> w2 = {double((-B - D) / (2 * A)), double((-B + D) / (2 * A))};
            double largest = 0;
            for (const double x : w2) largest = std::max(largest, std::sqrt(std::fabs(x)));
            REQUIRE(e.eigenvalues.size() == 4);
            std::sort(w2.begin(), w2.end());
            for (std::size_t i = 0; i < 2; ++i) {
                const double mag = std::sqrt(std::fabs(w2[i]));
                const auto z = e.eigenvalues[2 * i];
                const double got = w2[i] > 0 ? std::fabs(z.imag()) : std::fabs(z.real());
                CHECK(std::fabs(got - mag) <= 4 * 2.3e-16 * largest);
                CHECK(std::fabs(got - mag) <= 4 * 2.3e-16 * mag);  // and to a few ulp of itself
                CHECK((w2[i] > 0 ? z.real() : z.imag()) == 0.0);
                CHECK(e.eigenvalues[2 * i + 1] == -z);
            }
        }
    }
}
