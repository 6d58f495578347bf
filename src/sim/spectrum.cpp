#include "sim/spectrum.hpp"

#include "sim/elliptic.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace kyvadlo::sim {

namespace {

// The modulus of the motion: k^2 = sin^2(phi0/2) + (v0/2w)^2, and k'^2 = cos^2(phi0/2) - (v0/2w)^2
// formed directly (not as 1 - k^2, which loses k' near the separatrix). k'^2 < 0: rotation.
struct modulus {
    long double k2, kp2, w;
};
modulus modulus_of(double w2, double phi0, double v0) {
    const long double w = std::sqrt(static_cast<long double>(w2));
    const long double s = std::sin(0.5L * phi0), c = std::cos(0.5L * phi0), r = v0 / (2.0L * w);
    return {s * s + r * r, c * c - r * r, w};
}
}  // namespace

double simple_period(double w2, double phi0, double v0) {
    const auto [k2, kp2, w] = modulus_of(w2, phi0, v0);
    if (!(k2 > 0) || kp2 == 0) return 0;
    if (kp2 > 0) return double(4.0L * ellint_k_from_kp(std::sqrt(kp2)) / w);
    // Rotation: the modulus 1/k, its complement sqrt(1 - 1/k^2) = sqrt(-k'^2)/k.
    const long double k = std::sqrt(k2);
    return double(2.0L * ellint_k_from_kp(std::sqrt(-kp2) / k) / (k * w));
}

namespace {
// The series' modulus and its complement, in long double.
struct series_modulus {
    bool rotation;
    long double k, kp;
};
std::optional<series_modulus> series_modulus_of(double w2, double phi0, double v0) {
    const auto [k2, kp2, w] = modulus_of(w2, phi0, v0);
    if (!(k2 > 0) || kp2 == 0) return std::nullopt;
    const bool rotation = kp2 < 0;
    const long double k = rotation ? 1.0L / std::sqrt(k2) : std::sqrt(k2);
    return series_modulus{rotation, k, rotation ? std::sqrt(-kp2) * k : std::sqrt(kp2)};
}
}  // namespace

std::optional<simple_nome> simple_nome_of(double w2, double phi0, double v0) {
    const auto s = series_modulus_of(w2, phi0, v0);
    if (!s) return std::nullopt;
    const auto [K, Kp, q] = quarter_periods_of(s->k, s->kp);
    return simple_nome{s->rotation, double(s->k), double(K), double(Kp), double(q), simple_period(w2, phi0, v0)};
}

std::vector<spectral_line> simple_harmonics(double w2, double phi0, double v0, int max_harmonic) {
    std::vector<spectral_line> out;
    const double T = simple_period(w2, phi0, v0);
    const auto s = series_modulus_of(w2, phi0, v0);
    if (!(T > 0) || !s) return out;
    const bool rotation = s->rotation;
    const long double q = quarter_periods_of(s->k, s->kp).q;
    for (int m = 1; m <= max_harmonic; m += rotation ? 1 : 2) {
        long double a;
        if (rotation) {
            const long double p = std::pow(q, static_cast<long double>(m));
            a = 4.0L * p / (m * (1.0L + p * p));
        } else {
            const long double p = std::pow(q, 0.5L * m);  // q^(n - 1/2), m = 2n - 1
            a = 8.0L * p / (m * (1.0L + p * p));
        }
        if (!(a > 1e-300L)) break;
        out.push_back({m, double(m / static_cast<long double>(T)), double(a)});
    }
    return out;
}

void fft(std::vector<std::complex<double>>& a) {
    const std::size_t n = a.size();
    if (n == 0 || (n & (n - 1)) != 0) throw std::invalid_argument("fft: the length must be a power of two");
    for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit reversal
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    for (std::size_t len = 2; len <= n; len <<= 1) {
        // Twiddles from cos and sin of each angle, not by repeated multiplication, which drifts.
        const std::size_t half = len / 2;
        std::vector<std::complex<double>> tw(half);
        for (std::size_t j = 0; j < half; ++j) {
            const double t = -2.0 * std::numbers::pi * double(j) / double(len);
            tw[j] = {std::cos(t), std::sin(t)};
        }
        for (std::size_t i = 0; i < n; i += len)
            for (std::size_t j = 0; j < half; ++j) {
                const auto u = a[i + j], v = a[i + j + half] * tw[j];
                a[i + j] = u + v;
                a[i + j + half] = u - v;
            }
    }
}

std::vector<double> hann_amplitudes(std::span<const double> x) {
    const std::size_t n = x.size();
    if (n < 4 || (n & (n - 1)) != 0) throw std::invalid_argument("hann_amplitudes: the length must be a power of two, at least 4");
    double mean = 0;
    for (double v : x) mean += v;
    mean /= double(n);
    std::vector<std::complex<double>> a(n);
    double sum_w = 0;
    for (std::size_t j = 0; j < n; ++j) {
        const double w = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * double(j) / double(n)));
        sum_w += w;
        a[j] = (x[j] - mean) * w;
    }
    fft(a);
    std::vector<double> amp(n / 2 + 1);
    for (std::size_t k = 0; k <= n / 2; ++k) amp[k] = (k == 0 || k == n / 2 ? 1.0 : 2.0) * std::abs(a[k]) / sum_w;
    return amp;
}

}  // namespace kyvadlo::sim
