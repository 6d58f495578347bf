// The spectrum's numbers against independent references: the nome-series amplitudes against
// the Fourier series of cn (DLMF 22.11.2) integrated, and of am (DLMF 22.16.9), with K, K' from
// Boost.Math at 50 digits; the FFT peaks against the nome series on an undamped integrated
// motion and against signals of known lines, within their stated errors.
#include "sim/spectrum.hpp"
#include "sim/spectrum_peaks.hpp"

#include <doctest/doctest.h>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace kyvadlo;
using mp = boost::multiprecision::cpp_bin_float_50;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double deg = pi / 180;
constexpr double w2 = 9.8;

// K(k), K(k') and the nome of the modulus k, k' = sqrt(1 - k^2), at 50 digits.
struct ref_nome {
    mp K, Kp, q;
};
ref_nome reference_nome(const mp& k) {
    const mp kp = boost::multiprecision::sqrt(1 - k * k);
    ref_nome r{boost::math::ellint_1(k), boost::math::ellint_1(kp), 0};
    r.q = boost::multiprecision::exp(-boost::math::constants::pi<mp>() * r.Kp / r.K);
    return r;
}
}  // namespace

TEST_CASE("spectrum: libration amplitudes are 2k times the integral of DLMF 22.11.2's cn series") {
    // phi = 2 asin(k sn u), dphi/du = 2k cn u, and cn u = (2 pi / (k K)) sum_n q^(n+1/2) / (1 + q^(2n+1))
    // cos((2n+1) zeta), zeta = pi u / 2K (DLMF 22.11.2). Integrated from u = 0, where phi = 0:
    // phi = sum_n 8 q^(n+1/2) / ((2n+1)(1 + q^(2n+1))) sin((2n+1) zeta), at (2n+1)/T Hz, T = 4K/w.
    for (double a : {1.0, 30.0, 90.0, 120.0, 170.0, 179.0}) {
        CAPTURE(a);
        const double phi0 = a * deg;
        const mp k = boost::multiprecision::sin(mp(phi0) / 2);
        const auto ref = reference_nome(k);
        const mp T = 4 * ref.K / boost::multiprecision::sqrt(mp(w2));
        const auto lines = sim::simple_harmonics(w2, phi0, 0, 21);
        REQUIRE(lines.size() == 11);
        for (std::size_t n = 0; n < lines.size(); ++n) {
            CAPTURE(n);
            const mp qn = boost::multiprecision::pow(ref.q, mp(n) + mp(0.5));
            const mp amp = 2 * k * (2 * boost::math::constants::pi<mp>() / (k * ref.K)) * qn / (1 + qn * qn) * (2 * ref.K) /
                           (boost::math::constants::pi<mp>() * (2 * n + 1));
            CHECK(lines[n].harmonic == int(2 * n + 1));
            CHECK(std::fabs(lines[n].amplitude / double(amp) - 1) < 1e-14);
            CHECK(std::fabs(lines[n].hz * double(T) / double(2 * n + 1) - 1) < 1e-14);
        }
        const auto nome = sim::simple_nome_of(w2, phi0, 0);
        REQUIRE(nome);
        CHECK(!nome->rotation);
        CHECK(std::fabs(nome->K / double(ref.K) - 1) < 1e-15);
        CHECK(std::fabs(nome->Kp / double(ref.Kp) - 1) < 1e-15);
        CHECK(std::fabs(nome->q / double(ref.q) - 1) < 1e-14);
        CHECK(std::fabs(nome->period / double(T) - 1) < 1e-15);
    }
}

TEST_CASE("spectrum: rotation amplitudes are twice DLMF 22.16.9's series of am") {
    // am(u) = pi u / 2K + 2 sum_n q^n / (n (1 + q^(2n))) sin(2n zeta); phi = 2 am(u), u = k w t,
    // modulus m = 1/k = 2w / v0 from the bottom: 4 q^n / (n (1 + q^(2n))) at n/T, T = 2K(m)/(k w).
    for (double v0 : {6.3, 7.0, 12.0}) {
        CAPTURE(v0);
        const mp w = boost::multiprecision::sqrt(mp(w2)), m = 2 * w / mp(v0);
        const auto ref = reference_nome(m);
        const mp T = 2 * ref.K * m / w;
        const auto lines = sim::simple_harmonics(w2, 0, v0, 8);
        REQUIRE(lines.size() == 8);
        for (std::size_t n = 1; n <= 8; ++n) {
            const mp qn = boost::multiprecision::pow(ref.q, int(n));
            CHECK(std::fabs(lines[n - 1].amplitude / double(4 * qn / (n * (1 + qn * qn))) - 1) < 1e-14);
            CHECK(std::fabs(lines[n - 1].hz * double(T) / double(n) - 1) < 1e-14);
        }
        CHECK(sim::simple_nome_of(w2, 0, v0)->rotation);
    }
    CHECK(!sim::simple_nome_of(w2, 0, 0));                        // at rest
    CHECK(!sim::simple_nome_of(4, 0, 4));                         // on the separatrix, v0 = 2w exactly
}

TEST_CASE("spectrum FFT: an undamped integrated swing gives the nome series' lines within the stated errors") {
    // The damped model at c = 0 is integrated (dop853), never the closed form: its FFT peaks
    // against the exact harmonics. The errors must cover the truth (up to 1.5x) and not exceed it
    // hugely where the line is well resolved.
    sim::model m;
    m.kind = sim::model_kind::damped;
    m.c = 0;
    for (double a : {30.0, 120.0, 170.0}) {
        CAPTURE(a);
        const double phi0 = a * deg, D = sim::spectrum_default_duration(m);
        const auto f = sim::fft_spectrum_of(m, {phi0, 0, 0, 0}, D, sim::fft_sample_count(D, sim::spectrum_default_top_hz(m)), 1e-10, 6);
        const auto exact = sim::simple_harmonics(w2, phi0, 0, 41);
        REQUIRE(f.peaks.size() >= 2);
        double worst_ratio = 0;
        for (const auto& p : f.peaks) {
            CAPTURE(p.hz);
            // The exact line nearest the peak.
            const auto near = std::min_element(exact.begin(), exact.end(), [&](const auto& x, const auto& y) {
                return std::fabs(x.hz - p.hz) < std::fabs(y.hz - p.hz);
            });
            const double true_amp = std::fabs(p.amplitude - near->amplitude), true_hz = std::fabs(p.hz - near->hz);
            CAPTURE(near->harmonic);
            CAPTURE(true_amp);
            CAPTURE(p.amplitude_error);
            CHECK(true_amp <= 1.5 * p.amplitude_error);
            CHECK(true_hz <= 1.5 * p.hz_error);
            CHECK(p.amplitude_error < 0.5 * p.amplitude);  // a line, not noise
            worst_ratio = std::max(worst_ratio, true_amp / p.amplitude_error);
            // The panel's number: the largest bin, as hann_amplitudes reads it.
            CHECK(p.bin_amplitude == f.amplitudes[std::size_t(std::lround(p.bin_hz * D))]);
        }
        // The fundamental is found to a small fraction of itself.
        CHECK(f.peaks.front().amplitude_error < 1e-4 * f.peaks.front().amplitude);
        CHECK(worst_ratio > 0.05);  // not a bound so loose it says nothing (0.19 to 0.24 here)
    }
}

TEST_CASE("spectrum FFT: lines of a known signal, off the bins, and a decaying one within their errors") {
    const std::size_t n = 4096;
    const double D = 100;
    struct line { double hz, amplitude; };
    const std::vector<line> lines{{0.8137, 1.0}, {2.4411, 3e-3}, {5.1093, 2e-5}};
    for (double decay : {0.0, 0.01}) {
        CAPTURE(decay);
        std::vector<double> x(n);
        // A decaying line's amplitude is its mean over the window, weighted by the window.
        double weighted = 0, sum_w = 0;
        for (std::size_t j = 0; j < n; ++j) {
            const double t = D * double(j) / double(n), w = 0.5 * (1 - std::cos(2 * pi * double(j) / double(n)));
            weighted += w * std::exp(-decay * (t - D / 2));
            sum_w += w;
            for (const auto& l : lines) x[j] += l.amplitude * std::exp(-decay * (t - D / 2)) * std::sin(2 * pi * l.hz * t + 0.3);
        }
        const double mean = weighted / sum_w;
        const auto peaks = sim::spectral_peaks(sim::hann_amplitudes(x), D, 3, 0);
        REQUIRE(peaks.size() == 3);
        for (std::size_t i = 0; i < 3; ++i) {
            CAPTURE(i);
            CHECK(std::fabs(peaks[i].hz - lines[i].hz) <= 1.5 * peaks[i].hz_error);
            CAPTURE(peaks[i].amplitude_error);
            CHECK(std::fabs(peaks[i].amplitude - mean * lines[i].amplitude) <= 1.5 * peaks[i].amplitude_error);
            CHECK(peaks[i].amplitude_error < (decay == 0 ? 0.05 : 0.5) * lines[i].amplitude);
        }
    }
    // The window's response: 1 on a bin, 1/2 a bin away, sinc(x)/(1 - x^2) between for large n.
    CHECK(sim::hann_response(0, n) == 1);
    CHECK(sim::hann_response(1, n) == 0.5);
    CHECK(sim::hann_response(0.5, n) == doctest::Approx(std::sin(pi / 2) / (pi / 2) / 0.75).epsilon(1e-6));
}
