// Eigenvalues of a real 2x2 matrix, accurate where the textbook tr/2 +- sqrt(tr^2/4 - det)
// cancels (strong damping: one root many orders below the other) and where tr^2 or the entries'
// products would overflow or underflow (the discriminant is formed scaled), and the rounding
// bounds that decide whether the determinant, the trace or the discriminant is zero.
#pragma once

#include <complex>

namespace kyvadlo::sim {

struct eigen2 {
    // |large| >= |small|; a complex pair is (re + i im, re - i im) with im >= 0.
    std::complex<double> large, small;
    double det = 0;        // a d - b c, to about an ulp (compensated; unscaled)
    double half_trace = 0; // (a + d) / 2
    // sigma = 2^sigma_exp, the power of two just above max(|a - d|/2, sqrt|b| sqrt|c|): the
    // discriminant ((a - d)/2)^2 + b c = half_trace^2 - det is held as disc = that / sigma^2,
    // of order 1 (to about an ulp, as det), since unscaled it overflows or underflows.
    int sigma_exp = 0;
    double disc = 0;
    // ((a - d)/2)^2 + |b c|, in the same units: the size of the terms disc is the sum of.
    double disc_size = 0;
    // Bounds on det, 2 half_trace and disc (disc's in the same sigma^2 units) from the rounding
    // of the matrix's own entries: a value within its bound cannot be told from zero.
    double det_bound = 0, trace_bound = 0, disc_bound = 0;

    bool det_zero() const;
    bool trace_zero() const;
    bool disc_zero() const;
};

// [[a, b], [c, d]] with a d and b c finite: the small real root as det / large, never as a
// difference.
eigen2 eigenvalues2(double a, double b, double c, double d);

}  // namespace kyvadlo::sim
