// The spectrum of phi(t): the nome-series harmonics against a Hann-windowed FFT of the closed-form
// solution over whole periods, against their small-amplitude limits and the turning point, and the
// FFT itself against a direct DFT and a signal of known harmonics.
#include "sim/exact_simple.hpp"
#include "sim/spectrum.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

using namespace kyvadlo;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180;
constexpr double w2 = 9.8;

// The exact phi(t) at n samples over `periods` whole periods, the steady turning of a rotation
// taken off, through its Hann spectrum: bin (harmonic * periods) holds the harmonic.
std::vector<double> fft_of_exact(double phi0, double v0, int periods, std::size_t n) {
    const sim::simple_exact e(w2, phi0, v0);
    const double T = e.period();
    std::vector<double> t(n), x(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = periods * T * double(i) / double(n);
    const auto s = e.at(t);
    const double turn = e.regime() == sim::motion_regime::rotation ? (v0 > 0 ? 2 * pi : -2 * pi) / T : 0.0;
    for (std::size_t i = 0; i < n; ++i) x[i] = s[i][0] - turn * t[i];
    return sim::hann_amplitudes(x);
}
}  // namespace

TEST_CASE("spectrum: the nome-series harmonics are those of an FFT of the exact solution") {
    // 4 periods, 8192 samples: harmonic h on bin 4h; what lies above harmonic 1024 (aliased) is
    // below 1e-40 for these starts. Tolerance: 1e-12 rad absolute (the FFT's rounding on an angle
    // of size pi), and 1e-9 relative.
    const int periods = 4;
    const std::size_t n = 8192;
    struct start { double phi0, v0; };
    for (const start s : {start{30 * deg, 0}, start{120 * deg, 0}, start{170 * deg, 0}, start{20 * deg, 2.0},
                          start{0, 2.5 * std::sqrt(w2)}, start{1.0, -7.0}}) {
        INFO("phi0 = " << s.phi0 << ", v0 = " << s.v0);
        const auto lines = sim::simple_harmonics(w2, s.phi0, s.v0, 60);
        const auto amp = fft_of_exact(s.phi0, s.v0, periods, n);
        REQUIRE(!lines.empty());
        CHECK(sim::simple_period(w2, s.phi0, s.v0) == doctest::Approx(sim::simple_exact(w2, s.phi0, s.v0).period()).epsilon(1e-14));
        const bool rotation = sim::simple_exact(w2, s.phi0, s.v0).regime() == sim::motion_regime::rotation;
        for (const auto& l : lines) {
            INFO("harmonic " << l.harmonic);
            const double a = amp[std::size_t(l.harmonic * periods)];
            CHECK(std::fabs(a - l.amplitude) <= 1e-12 + 1e-9 * l.amplitude);
            CHECK(l.hz == doctest::Approx(l.harmonic / sim::simple_period(w2, s.phi0, s.v0)).epsilon(1e-15));
        }
        // Libration has only odd harmonics: the even ones are absent from the FFT too.
        if (!rotation)
            for (int h = 2; h <= 40; h += 2) CHECK(amp[std::size_t(h * periods)] < 1e-12);
    }
}

TEST_CASE("spectrum: small amplitudes, phi0 at the fundamental and phi0^3/192 at the third harmonic") {
    for (double phi0 : {1e-3, 1e-2, 0.05}) {
        INFO("phi0 = " << phi0);
        const auto lines = sim::simple_harmonics(w2, phi0, 0, 5);
        REQUIRE(lines.size() == 3);
        CHECK(lines[0].harmonic == 1);
        CHECK(lines[1].harmonic == 3);
        // a1 = phi0 (1 + phi0^2/192 + O(phi0^4)), a3 = phi0^3/192 (1 + O(phi0^2)).
        CHECK(std::fabs(lines[0].amplitude / phi0 - 1) < 0.01 * phi0 * phi0);
        CHECK(std::fabs(lines[1].amplitude / (phi0 * phi0 * phi0 / 192) - 1) < 0.5 * phi0 * phi0);
        // The fundamental at the linear model's frequency w / 2 pi, to O(phi0^2/16).
        CHECK(std::fabs(lines[0].hz / (std::sqrt(w2) / (2 * pi)) - 1) < phi0 * phi0 / 15);
    }
}

TEST_CASE("spectrum: the harmonics add up to phi0 at the turning point") {
    // From rest the series is in sin of theta, with theta = pi/2 at the turning point: phi0 =
    // a1 - a3 + a5 - ...
    for (double phi0 : {10 * deg, 90 * deg, 170 * deg, 179 * deg}) {
        INFO("phi0 = " << phi0);
        const auto lines = sim::simple_harmonics(w2, phi0, 0, 4001);
        double sum = 0;
        for (const auto& l : lines) sum += ((l.harmonic / 2) % 2 == 0 ? 1 : -1) * l.amplitude;
        CHECK(sum == doctest::Approx(phi0).epsilon(1e-13));
    }
    CHECK(sim::simple_harmonics(w2, 0, 0, 9).empty());                       // at rest
    CHECK(sim::simple_harmonics(4.0, 0, 4.0, 9).empty());                    // the separatrix (w = 2)
}

TEST_CASE("spectrum: the FFT against a direct DFT, and a known signal's amplitudes") {
    std::vector<std::complex<double>> a(64), direct(64);
    for (std::size_t j = 0; j < a.size(); ++j) a[j] = {std::sin(0.37 * double(j * j) + 1.0), std::cos(1.3 * double(j))};
    for (std::size_t k = 0; k < a.size(); ++k)
        for (std::size_t j = 0; j < a.size(); ++j) direct[k] += a[j] * std::polar(1.0, -2 * pi * double(j * k) / 64.0);
    sim::fft(a);
    for (std::size_t k = 0; k < a.size(); ++k) CHECK(std::abs(a[k] - direct[k]) < 1e-12);

    // 2 + 0.7 sin(2 pi 5 j/n) + 1e-3 cos(2 pi 37 j/n + 0.3): bins 5 and 37 read 0.7 and 1e-3 (to
    // 1e-14), the bins beside them half as much (the Hann window's leakage), the rest nothing.
    const std::size_t n = 1024;
    std::vector<double> x(n);
    for (std::size_t j = 0; j < n; ++j)
        x[j] = 2 + 0.7 * std::sin(2 * pi * 5 * double(j) / n) + 1e-3 * std::cos(2 * pi * 37 * double(j) / n + 0.3);
    const auto amp = sim::hann_amplitudes(x);
    REQUIRE(amp.size() == n / 2 + 1);
    CHECK(amp[5] == doctest::Approx(0.7).epsilon(1e-14));
    CHECK(amp[4] == doctest::Approx(0.35).epsilon(1e-13));
    CHECK(amp[37] == doctest::Approx(1e-3).epsilon(1e-11));
    CHECK(amp[0] < 1e-15);
    for (std::size_t k : {std::size_t(10), std::size_t(20), std::size_t(100), n / 2}) CHECK(amp[k] < 1e-14);
    CHECK_THROWS(sim::hann_amplitudes(std::vector<double>(1000, 0.0)));
}
