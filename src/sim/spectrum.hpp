// The amplitude spectrum of a motion's angle phi(t): the harmonics of the simple pendulum exactly,
// from its nome series (exact_series.hpp), and a Hann-windowed FFT of sampled angles otherwise.
#pragma once

#include <complex>
#include <optional>
#include <span>
#include <vector>

namespace kyvadlo::sim {

// One harmonic of a periodic phi(t): phi = ... + amplitude sin(2 pi hz t + phase) + ...
struct spectral_line {
    int harmonic = 1;        // multiple of the fundamental 1/T
    double hz = 0;           // harmonic / T
    double amplitude = 0;    // rad
};

// The harmonics of the undamped simple pendulum phi'' + w2 sin phi = 0 from (phi0, v0), up to
// harmonic `max_harmonic`, from the closed form's Fourier series in the nome q:
// - libration (period T = 4K/w): phi = sum 8 q^(n-1/2) / ((2n-1)(1 + q^(2n-1))) sin((2n-1) theta),
//   only odd harmonics;
// - rotation (one turn in T = 2K(1/k)/(k w)): phi - 2 pi t/T = sum 4 q^n / (n (1 + q^(2n))) sin(n theta),
//   the oscillation about the steady turning.
// Harmonics whose amplitude underflows are left out. Empty at rest and on the separatrix (no period).
std::vector<spectral_line> simple_harmonics(double w2, double phi0, double v0, int max_harmonic);
// The period whose harmonics simple_harmonics gives, s; 0 where there is none.
double simple_period(double w2, double phi0, double v0);

// What those series are made of: the modulus of the Jacobi functions (k in libration, 1/k in
// rotation), its quarter periods K and K' and nome q = exp(-pi K'/K), and the period.
struct simple_nome {
    bool rotation = false;
    double k = 0, K = 0, Kp = 0, q = 0, period = 0;
};
// Empty at rest and on the separatrix (no period).
std::optional<simple_nome> simple_nome_of(double w2, double phi0, double v0);

// In-place radix-2 FFT, X_k = sum_j x_j exp(-2 pi i jk/n); n a power of two.
void fft(std::vector<std::complex<double>>& a);

// The amplitude spectrum of n equally spaced samples (n a power of two, >= 4) under the periodic
// Hann window w_j = (1 - cos(2 pi j/n))/2: bins k = 0 .. n/2, bin k at k / (n dt) Hz, value
// 2 |X_k| / sum w (|X_0| / sum w at k = 0), so that a sinusoid on a bin reads its amplitude there
// and leaks only into the bins beside it. The mean is removed first.
std::vector<double> hann_amplitudes(std::span<const double> x);

}  // namespace kyvadlo::sim
