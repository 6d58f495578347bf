// The nome (Fourier) series of the simple pendulum's motion and its stepped samples, against
// the Jacobi functions' closed form evaluated sample by sample (within 2.5 ulp of 50 digits:
// test_exact_multiprecision.cpp).
#include "sim/elliptic.hpp"
#include "sim/exact_series.hpp"
#include "sim/exact_simple.hpp"
#include "sim/simulate.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace kyvadlo;

namespace {
constexpr double deg = std::numbers::pi / 180;
constexpr double w2 = 9.8;
constexpr double eps = std::numeric_limits<double>::epsilon();

long double series_angle(const sim::nome_series& s, double t) {
    const long double theta = s.rate * t + s.phase;
    long double phi = s.secular ? theta : 0.0L;
    for (std::size_t j = 0; j < s.a.size(); ++j) phi += s.a[j] * std::sin(s.harmonic(j) * theta);
    return phi;
}
}  // namespace

TEST_CASE("exact series: summed directly, the nome series is the closed form in libration and rotation") {
    const long double w = std::sqrt(static_cast<long double>(w2));  // as simple_exact takes it
    const auto ts = sim::sample_times(25.0, 397);
    // Released from rest at phi0: sin(phi/2) = k sn(w t + K), k = sin(phi0/2), k' = cos(phi0/2).
    for (double a : {1.0, 10.0, 90.0, 150.0, 170.0}) {
        CAPTURE(a);
        const double phi0 = a * deg;
        const long double k = std::sin(0.5L * phi0), kp = std::cos(0.5L * phi0);
        const auto s = sim::nome_series_of(false, k, kp, w, sim::ellint_k_from_kp(kp), 64);
        REQUIRE(s);
        const sim::simple_exact ex(w2, phi0, 0);
        double worst = 0;
        for (double t : ts) worst = std::max(worst, std::fabs(double(series_angle(*s, t)) - ex.at(t)[0]));
        CHECK(worst <= 4 * eps * phi0);
    }
    // Rotating from the bottom at v0 = 2 kk w: phi/2 = am(kk w t | 1/kk).
    for (double kk : {1.05, 1.25, 3.0}) {
        CAPTURE(kk);
        const long double k = 1.0L / kk, kp = std::sqrt(1.0L - k * k);
        const auto s = sim::nome_series_of(true, k, kp, kk * w, 0.0L, 64);
        REQUIRE(s);
        const sim::simple_exact ex(w2, 0, double(2 * kk * w));
        double worst = 0, scale = 1;
        for (double t : ts) {
            const double phi = ex.at(t)[0];
            worst = std::max(worst, std::fabs(double(series_angle(*s, t)) - phi));
            scale = std::max(scale, std::fabs(phi));
        }
        CHECK(worst <= 4 * eps * scale);
    }
}

TEST_CASE("exact series: a handful of harmonics away from the separatrix, the addition theorems near it") {
    const auto ts = sim::sample_times(20.0, 1000);
    auto harmonics = [&](double phi0, double v0) {
        const sim::simple_exact ex(w2, phi0, v0);
        return sim::simple_exact_samples(ex, static_cast<long double>(ts[1]) - ts[0]).harmonics();
    };
    CHECK(harmonics(10 * deg, 0) <= 6);
    CHECK(harmonics(90 * deg, 0) <= 13);
    CHECK(harmonics(170 * deg, 0) <= 32);
    CHECK(harmonics(170 * deg, 0) > harmonics(90 * deg, 0));
    CHECK(harmonics(0, 2.5 * std::sqrt(w2)) > 0);
    CHECK(harmonics(179.99 * deg, 0) == 0);
    CHECK(harmonics(0, 2.0001 * std::sqrt(w2)) == 0);
}

TEST_CASE("exact series: stepped samples keep angle and rate to rounding over many anchors, in any chunks") {
    const double w = std::sqrt(w2);
    struct start {
        double phi0, v0;
    };
    for (const start& st : {start{10 * deg, 0}, start{90 * deg, 1.0}, start{170 * deg, 0}, start{0, 2.5 * w},
                            start{1.0, -7.0}, start{-2.0, 0.3}, start{20.0, -0.5}}) {
        CAPTURE(st.phi0);
        CAPTURE(st.v0);
        const sim::simple_exact ex(w2, st.phi0, st.v0);
        // 5000 samples: twenty anchors of the first harmonic, 156 of the others.
        const auto ts = sim::sample_times(300.0, 5000);
        const long double h = static_cast<long double>(ts[1]) - ts[0];
        sim::simple_exact_samples whole(ex, h);
        REQUIRE(whole.harmonics() > 0);
        std::vector<sim::state2> all(ts.size());
        whole.fill(std::span<const double>(ts), std::span<sim::state2>(all));
        double worst_phi = 0, worst_v = 0, scale_phi = 1, scale_v = 1;
        for (std::size_t i = 0; i < ts.size(); ++i) {
            const auto x = ex.at(ts[i]);
            worst_phi = std::max(worst_phi, std::fabs(all[i][0] - x[0]));
            worst_v = std::max(worst_v, std::fabs(all[i][1] - x[1]));
            scale_phi = std::max(scale_phi, std::fabs(x[0]));
            scale_v = std::max(scale_v, std::fabs(x[1]));
        }
        CHECK(worst_phi <= 8 * eps * scale_phi);
        CHECK(worst_v <= 8 * eps * scale_v);
        // In chunks of 1, 7 and 300 (an animation's frames): the same bytes.
        for (std::size_t chunk : {1, 7, 300}) {
            CAPTURE(chunk);
            sim::simple_exact_samples pieces(ex, h);
            std::vector<sim::state4> got(ts.size());
            for (std::size_t i = 0; i < ts.size(); i += chunk) {
                const std::size_t len = std::min(chunk, ts.size() - i);
                pieces.fill(std::span<const double>(ts).subspan(i, len), std::span<sim::state4>(got).subspan(i, len));
            }
            std::size_t differ = 0;
            for (std::size_t i = 0; i < ts.size(); ++i) differ += got[i][0] != all[i][0] || got[i][1] != all[i][1];
            CHECK(differ == 0);
        }
    }
}

TEST_CASE("exact series: a million stepped samples stay on the closed form") {
    // About 200 periods at 5000 samples a small-amplitude period (later on, the phase's own rounding in long double
    // reaches 1e-14 at 10^4 periods, in this form and in the Jacobi functions' alike): the first
    // harmonic's long-double steps would drift by ~1e-14 without their anchors.
    for (const double v0 : {0.0, 2.5 * std::sqrt(w2)}) {
        CAPTURE(v0);
        const sim::simple_exact ex(w2, v0 == 0 ? 2.0 : 0.0, v0);
        const auto ts = sim::sample_times(200 * 2.007, 1'000'000);
        const auto got = ex.at(std::span<const double>(ts));
        double worst = 0, scale = 1;
        for (std::size_t i = 0; i < ts.size(); i += 997) {
            const double phi = ex.at(ts[i])[0];
            worst = std::max(worst, std::fabs(got[i][0] - phi));
            scale = std::max(scale, std::fabs(phi));
        }
        CHECK(worst <= 8 * eps * scale);
    }
}

TEST_CASE("exact series: energy to rounding over 10^5 periods, where a time's rounding is 3e-11 s") {
    // At t ~ 2e5 s a sample's time differs from t0 + i h by up to an ulp of t: the rate's
    // correction for it needs the second derivative to full precision, not to a thousandth.
    for (const double phi0 : {90 * deg, 170 * deg}) {
        CAPTURE(phi0);
        const sim::simple_exact ex(w2, phi0, 0);
        const auto ts = sim::sample_times(1e5 * 2.007, 1000);
        const auto xs = ex.at(std::span<const double>(ts));
        const double e0 = -w2 * std::cos(phi0);
        double worst = 0;
        for (const auto& x : xs) worst = std::max(worst, std::fabs(0.5 * x[1] * x[1] - w2 * std::cos(x[0]) - e0));
        // In units of w^2, the energy's scale: 2.2e-15 measured at 170 deg (5e-16 with the
        // Jacobi functions, whose rate is one rounding of 2 k w cn); 8.7e-15 with the second
        // derivative summed to a thousandth, 1.4e-11 with two of its harmonics.
        CHECK(worst <= 16 * eps * w2);
    }
}

TEST_CASE("exact series: truncated to a tolerance, fewer harmonics, the error within the stated bound") {
    const auto ts = sim::sample_times(50.0, 3001);
    const long double h = static_cast<long double>(ts[1]) - ts[0];
    sim::model m;
    m.kind = sim::model_kind::simple;
    for (const double phi0 : {30 * deg, 120 * deg, 170 * deg}) {
        CAPTURE(phi0);
        const sim::simple_exact ex(m.g / m.l, phi0, 0);
        const sim::simple_exact_samples full(ex, h);
        sim::simple_exact_samples cut(ex, h, 1e-8);
        CHECK(full.truncation() < 1e-16);
        CHECK(cut.truncation() > 0);
        CHECK(cut.truncation() <= 1e-8);
        CHECK(cut.harmonics() < full.harmonics());
        const auto tr = sim::simulate_exact(m, cut, ts);
        double worst = 0;
        for (std::size_t i = 0; i < ts.size(); ++i) worst = std::max(worst, std::fabs(tr.x[i][0] - ex.at(ts[i])[0]));
        CHECK(worst <= cut.truncation() + 16 * eps);
        CHECK(worst > 1e-3 * cut.truncation());  // the bound is not loose by orders of magnitude
        CHECK(tr.error_estimate == cut.truncation() + tr.input_error);
        CHECK(tr.input_error < 1e-12);
    }
}

TEST_CASE("exact series: the series and the addition theorems, two independent ways of stepping, agree to rounding") {
    const double w = std::sqrt(w2);
    const auto ts = sim::sample_times(40.0, 2000);
    const long double h = static_cast<long double>(ts[1]) - ts[0];
    for (const auto& [phi0, v0] : std::vector<std::pair<double, double>>{{10 * deg, 0}, {90 * deg, 0}, {170 * deg, 0}, {0, 2.5 * w}, {-1.0, -7.0}}) {
        CAPTURE(phi0);
        CAPTURE(v0);
        const sim::simple_exact ex(w2, phi0, v0);
        sim::simple_exact_samples series(ex, h), theorems(ex, h, 0.0, 0);
        REQUIRE(series.harmonics() > 0);
        REQUIRE(theorems.harmonics() == 0);
        std::vector<sim::state2> a(ts.size()), b(ts.size());
        series.fill(std::span<const double>(ts), std::span<sim::state2>(a));
        theorems.fill(std::span<const double>(ts), std::span<sim::state2>(b));
        double apart = 0, rate_apart = 0, scale = 1, rate_scale = 1;
        for (std::size_t i = 0; i < ts.size(); ++i) {
            apart = std::max(apart, std::fabs(a[i][0] - b[i][0]));
            rate_apart = std::max(rate_apart, std::fabs(a[i][1] - b[i][1]));
            scale = std::max(scale, std::fabs(b[i][0]));
            rate_scale = std::max(rate_scale, std::fabs(b[i][1]));
        }
        CHECK(apart <= 8 * eps * scale);
        CHECK(rate_apart <= 8 * eps * rate_scale);
    }
}
