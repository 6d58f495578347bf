// The simple pendulum's exact motion as a Fourier series in the nome q = exp(-pi K'/K), and a
// stepper that samples it at equally spaced times.
//
// With theta = rate t + phase (rate = pi w / 2K in libration, pi k w / K(1/k) in rotation):
// - libration:  phi = sum_{n>=1} 8 q^(n-1/2) / ((2n-1)(1 + q^(2n-1))) sin((2n-1) theta)
// - rotation:   phi = theta + sum_{n>=1} 4 q^n / (n (1 + q^(2n))) sin(n theta)
// (the Fourier series of 2 asin(k sn u) and of 2 am(u); checked against 40-digit mpmath
// evaluations to 1e-40). Away from the separatrix q is small (4.8e-4 at 10 deg, e^-pi at 90 deg,
// 0.28 at 170 deg), so a handful of harmonics give the angle to rounding, and stepping each
// harmonic by a fixed rotation costs a few multiplications a sample: no square root, division
// or atan2, where the Jacobi functions' addition theorems need all three.
#pragma once

#include "sim/models.hpp"

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace kyvadlo::sim {

struct nome_series {
    long double rate = 0.0L, phase = 0.0L;  // theta = rate t + phase
    bool secular = false;                   // rotation: theta itself is part of phi
    std::vector<long double> a;             // a[j]: the coefficient of sin(m_j theta)
    double tail = 0.0;                      // a bound on the harmonics left out (rad)
    // m_j, the harmonic of a[j]: 2j + 1 in libration, j + 1 in rotation.
    long double harmonic(std::size_t j) const {
        return secular ? static_cast<long double>(j + 1) : static_cast<long double>(2 * j + 1);
    }
};

// The series for the modulus k (0 < k < 1, k' = sqrt(1 - k^2) given) of sn, cn, dn of
// u = scale t + u0: libration when `rotation` is false (phi/2 = asin(k sn u)), rotation
// (phi/2 = am u) otherwise. The harmonics left out add up to rounding of the angle, or to at
// most `tail` rad where that is more. Empty where it would take more than `max_terms` harmonics
// (near the separatrix, where q -> 1).
std::optional<nome_series> nome_series_of(bool rotation, long double k, long double kp, long double scale,
                                          long double u0, std::size_t max_terms, double tail = 0.0);

// The series' angle and rate at t0, t0 + h, t0 + 2h, ...: each harmonic turned on by its own
// fixed rotation from sample to sample. The first harmonic, which carries almost all of the
// angle, steps in long double and is anchored afresh (theta's sine and cosine evaluated) every
// 256 samples; the others, a fraction q of it and less, step in double and are made afresh from
// the first every 32.
class series_samples {
public:
    // phi = sign (series) + offset: the direction of a rotation and the turns removed from phi0.
    series_samples(const nome_series& s, long double h, double sign, long double offset);
    // The states at the next `times`, which are t0 + i h to within their own rounding: phi and
    // its rate into the first two elements of each of `out` (state2 or state4; the rest kept).
    template <class State>
    void fill(std::span<const double> times, std::span<State> out);
    std::size_t harmonics() const { return 1 + rest_; }
    double tail() const { return tail_; }  // the bound on the harmonics left out (rad)

private:
    void anchor(double t);  // theta, and the first harmonic's sine and cosine, at t
    void spread();          // the others' from the first's
    long double rate_, phase_, step_, h_;
    bool secular_;
    double rate_d_;
    double sign_;
    long double offset_;
    double tail_;
    // The first harmonic: coefficients of phi (long double), its rate and its second derivative
    // (double); the step's rotation; the current sine and cosine.
    long double a1_;
    double b1_, d1_;
    long double cs1_, sn1_, s1_ = 0.0L, c1_ = 1.0L;
    // The others, as arrays of width_ each, one after another in v_: the coefficients a, the
    // cosine and sine of the step times m, and a sin(m theta), a cos(m theta) now.
    std::size_t rest_ = 0, width_ = 0;  // harmonics, and the arrays' length (whole lanes)
    std::vector<double> v_;
    long double theta_ = 0.0L;  // theta at the last anchor
    double anchor_t_ = 0.0;
    std::size_t count_ = 0;     // samples since the last anchor
};

}  // namespace kyvadlo::sim
