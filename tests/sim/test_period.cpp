// The exact period against a 50-digit AGM, and the approximations' known behaviour.
#include "core/error.hpp"
#include "helpers.hpp"
#include "sim/crossings.hpp"
#include "sim/period.hpp"

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <doctest/doctest.h>

#include <functional>
#include <map>
#include <string>

using namespace kyvadlo;
using namespace kyvadlo::test;

namespace {

using big = boost::multiprecision::cpp_bin_float_50;

// T/T0 = 1 / AGM(1, cos(phi0/2)) in 50 digits, phi0 taken exactly as the double it is.
double ratio_50_digits(double phi0) {
    big a = 1, b = boost::multiprecision::cos(big(phi0) / 2);
    for (int i = 0; i < 100; ++i) {
        const big an = (a + b) / 2;
        b = boost::multiprecision::sqrt(a * b);
        a = an;
    }
    return static_cast<double>(1 / a);
}

const sim::period_approximation& approx(std::string_view name) {
    for (const auto& a : sim::period_approximations())
        if (a.name == name) return a;
    throw std::runtime_error("no approximation " + std::string(name));
}

}  // namespace

TEST_CASE("period: exact to 1e-12 relative up to phi0 = pi - 1e-9") {
    for (double phi0 : {1e-8, 1e-3, 0.1, 10 * deg, 45 * deg, 90 * deg, 120 * deg, 150 * deg,
                        170 * deg, 179 * deg, 179.99 * deg, pi - 1e-6, pi - 1e-8, pi - 1e-9,
                        -(pi - 1e-9)}) {
        CAPTURE(phi0);
        const double expected = ratio_50_digits(phi0);
        CHECK(std::fabs(sim::period_ratio_exact(phi0) - expected) <= 1e-12 * expected);
    }
    CHECK(sim::period_small_angle(1.0, 9.8) == doctest::Approx(2 * pi * std::sqrt(1 / 9.8)).epsilon(1e-15));
}

TEST_CASE("period: amplitudes |phi0| >= pi are refused") {
    CHECK_THROWS_AS(sim::period_exact(pi, 1, 9.8), value_error);
    CHECK_THROWS_AS(sim::period_exact(4.0, 1, 9.8), value_error);
    CHECK_THROWS_AS(sim::period_exact(std::nan(""), 1, 9.8), value_error);
}

TEST_CASE("period: the exact period equals 4 sqrt(l/g) K(k) (thesis 4.6) and the measured one") {
    const auto m = single(sim::model_kind::simple);
    for (double phi0 : {20 * deg, 100 * deg, 175 * deg}) {
        CAPTURE(phi0);
        const double T = sim::period_exact(phi0, m.l, m.g);
        // Crossings of phi = 0 from below, on dopri5 dense output at tol 1e-12.
        const auto c = sim::upward_crossings(m, {phi0, 0.0}, 10.5 * T, 0, 0.0, 1e-12);
        REQUIRE(c.size() == 10);
        CHECK(sim::mean_spacing(c) == doctest::Approx(T).epsilon(1e-9));
    }
}

TEST_CASE("period approximations: small-angle limit and the first series term") {
    // Every approximation but T0 and the log asymptote reproduces T/T0 = 1 + phi0^2/16 + O(phi0^4).
    const double phi0 = 1e-3;
    for (const auto& a : sim::period_approximations()) {
        CAPTURE(a.name);
        if (a.name == "T0" || a.name == "log-asymptote") continue;
        const double second = (a.ratio(phi0) - 1.0) / (phi0 * phi0);
        CHECK(second == doctest::Approx(1.0 / 16).epsilon(1e-3));
    }
    CHECK(approx("T0").ratio(1.0) == 1.0);
}

TEST_CASE("period approximations: the thesis's reading of its Figure 4.4") {
    // On (0, pi/2) T_log is the most accurate of the thesis's three, T0 the worst.
    for (double phi0 = 5 * deg; phi0 < 90 * deg; phi0 += 5 * deg) {
        const double T = sim::period_ratio_exact(phi0);
        const double e_log = std::fabs(approx("lima-arun").ratio(phi0) - T);
        const double e_br = std::fabs(approx("bernoulli").ratio(phi0) - T);
        const double e_t0 = std::fabs(1.0 - T);
        CAPTURE(phi0);
        CHECK(e_log < e_br);
        CHECK(e_br < e_t0);
    }
    // Lima-Arun stays within 0.25 % of T up to 90 deg (their stated accuracy for the range).
    CHECK(std::fabs(approx("lima-arun").ratio(90 * deg) / sim::period_ratio_exact(90 * deg) - 1) < 2.5e-3);
}

TEST_CASE("period approximations: the series' partial sums converge to T from below") {
    for (double phi0 : {30 * deg, 90 * deg, 150 * deg}) {
        const double T = sim::period_ratio_exact(phi0);
        double prev = 0.0;
        for (int n = 1; n <= 60; ++n) {
            const double s = sim::period_ratio_series(phi0, n);
            REQUIRE(s >= prev);  // strictly larger until the terms fall below rounding
            REQUIRE(s <= T * (1 + 1e-15));
            prev = s;
        }
        CHECK(sim::period_ratio_series(phi0, 400) == doctest::Approx(T).epsilon(1e-12));
    }
}

TEST_CASE("period approximations: the logarithmic asymptote and AGM cuts near pi") {
    const double phi0 = 179.99 * deg;
    const double T = sim::period_ratio_exact(phi0);
    CHECK(std::fabs(approx("log-asymptote").ratio(phi0) / T - 1) < 1e-8);
    // Cutting the AGM later is better; two steps beat one everywhere on (0, 179 deg].
    for (double p = 10 * deg; p <= 179 * deg; p += 10 * deg) {
        const double t = sim::period_ratio_exact(p);
        CHECK(std::fabs(approx("agm-2").ratio(p) - t) < std::fabs(approx("agm-1").ratio(p) - t));
    }
    CHECK(std::fabs(approx("agm-2").ratio(90 * deg) / sim::period_ratio_exact(90 * deg) - 1) < 1e-4);
}

TEST_CASE("period: the slips of the thesis are not reproduced") {
    // Sec. 3.2: f0 = (1/2pi) sqrt(g/l), so T0 f0 = 1 (not sqrt(1/2pi) sqrt(g/l)).
    const double l = 2.0, g = 9.8;
    const double f0 = 1.0 / (2 * pi) * std::sqrt(g / l);
    CHECK(sim::period_small_angle(l, g) * f0 == doctest::Approx(1.0).epsilon(1e-15));
    // Sec. 4.3: for |phi0| < pi/2, a = cos(phi0/2) lies in (sqrt(2)/2, 1]: T_log is finite
    // and above T0 there, and a = sqrt(2)/2 is reached only at phi0 = pi/2.
    for (double p = 1 * deg; p < 90 * deg; p += 1 * deg) {
        const double a = std::cos(p / 2);
        REQUIRE(a > std::sqrt(2.0) / 2);
        REQUIRE(a <= 1.0);
    }
}

TEST_CASE("period approximations: each equals its published formula, written out here") {
    // Each formula as its source prints it, in long double and without the library's rewritings
    // (log1p, sin^2 of a quarter angle, the shared series code).
    using ld = long double;
    const auto series = [](ld phi0, int terms) {
        ld k2 = std::sin(phi0 / 2) * std::sin(phi0 / 2), sum = 0;
        for (int n = 0; n < terms; ++n) {
            // ((2n)! / (2^n n!)^2)^2 = (binomial(2n, n) / 4^n)^2
            const ld c = std::exp(std::lgamma(ld(2 * n + 1)) - 2 * std::lgamma(ld(n + 1))) / std::pow(4.0L, n);
            sum += c * c * std::pow(k2, n);
        }
        return sum;
    };
    const std::map<std::string, std::function<ld(ld)>> published{
        {"T0", [](ld) { return 1.0L; }},
        {"bernoulli", [](ld p) { return 1 + p * p / 16; }},  // 1 + phi0^2/16
        {"lima-arun", [](ld p) { const ld a = std::cos(p / 2); return -std::log(a) / (1 - a); }},
        {"series-2", [&](ld p) { return series(p, 2); }},
        {"series-3", [&](ld p) { return series(p, 3); }},
        {"series-5", [&](ld p) { return series(p, 5); }},
        {"series-10", [&](ld p) { return series(p, 10); }},
        {"kidd-fogg", [](ld p) { return 1 / std::sqrt(std::cos(p / 2)); }},
        // Ganley (1985): T = T0 sqrt(x / sin x), x = (sqrt 3 / 2) phi0.
        {"ganley", [](ld p) { const ld x = std::sqrt(3.0L) / 2 * p; return std::sqrt(x / std::sin(x)); }},
        // Molina (1997): T = T0 (phi0 / sin phi0)^(3/8).
        {"molina", [](ld p) { return std::pow(p / std::sin(p), 0.375L); }},
        {"agm-1", [](ld p) { return 2 / (1 + std::cos(p / 2)); }},
        {"agm-2", [](ld p) { const ld a = std::cos(p / 2); return 2 / ((1 + a) / 2 + std::sqrt(a)); }},
        {"log-asymptote", [](ld p) { return 2 / std::acos(-1.0L) * std::log(4 / std::cos(p / 2)); }},
    };
    CHECK(published.size() == sim::period_approximations().size());
    for (const auto& a : sim::period_approximations()) {
        CAPTURE(a.name);
        const auto it = published.find(std::string(a.name));
        REQUIRE(it != published.end());
        for (double deg_amp : {1.0, 10.0, 30.0, 60.0, 90.0, 120.0, 150.0, 160.0, 175.0}) {
            CAPTURE(deg_amp);
            const double phi0 = deg_amp * deg;
            const double expected = double(it->second(phi0));
            CHECK(std::fabs(a.ratio(phi0) - expected) <= 1e-13 * expected);
        }
    }
}

TEST_CASE("period approximations: Ganley within 5 % to 160 deg, Molina's error at 160 deg") {
    // Ganley's stated accuracy: under 5 % up to 160 deg, -4.8 % there (below T).
    for (double p = 5; p <= 160; p += 5) {
        const double e = approx("ganley").ratio(p * deg) / sim::period_ratio_exact(p * deg) - 1;
        CAPTURE(p);
        CHECK(std::fabs(e) < 0.05);
    }
    const double at160 = sim::period_ratio_exact(160 * deg);
    CHECK(approx("ganley").ratio(160 * deg) / at160 - 1 == doctest::Approx(-0.0477).epsilon(0.01));
    CHECK(approx("molina").ratio(160 * deg) / at160 - 1 == doctest::Approx(0.0948).epsilon(0.01));
}

TEST_CASE("period: k, K, K' and q of a release from rest against Boost.Math at 50 digits") {
    // From near 0, where K' = K(k') grows as ln(4/k), to near pi, where K grows as ln(4/k').
    for (double phi0 : {1e-12, 1e-6, 10 * deg, 90 * deg, 170 * deg, 179.9999 * deg, pi - 1e-12, std::nextafter(pi, 0.0)}) {
        CAPTURE(phi0);
        const big k = boost::multiprecision::sin(big(phi0) / 2), kp = boost::multiprecision::cos(big(phi0) / 2);
        // ellint_1(k') at 50 digits of k' = cos(phi0/2) (not 1 - k^2, which would lose it near pi).
        const big K = boost::math::ellint_1(k), Kp = boost::math::ellint_1(kp);
        const big q = boost::multiprecision::exp(-boost::math::constants::pi<big>() * Kp / K);
        const auto got = sim::period_modulus_of(phi0);
        CHECK(std::fabs(got.k / double(k) - 1) < 1e-15);
        CHECK(std::fabs(got.kp / double(kp) - 1) < 1e-15);
        CHECK(std::fabs(got.K / double(K) - 1) < 1e-14);
        CHECK(std::fabs(got.Kp / double(Kp) - 1) < 1e-14);
        CHECK(std::fabs(got.q / double(q) - 1) < 1e-13);
        // T = 4 sqrt(l/g) K (thesis 4.6).
        CHECK(std::fabs(sim::period_exact(phi0, 1, 9.8) / (4 * std::sqrt(1 / 9.8) * got.K) - 1) < 1e-14);
    }
    const auto rest = sim::period_modulus_of(0);
    CHECK(rest.k == 0);
    CHECK(rest.q == 0);
    CHECK(std::isinf(rest.Kp));
}
