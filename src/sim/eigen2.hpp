// Eigenvalues of a real 2x2 matrix, accurate where the textbook tr/2 +- sqrt(tr^2/4 - det)
// cancels (strong damping: one root many orders below the other), and the rounding bounds
// that decide whether the determinant, the trace or the discriminant is zero.
#pragma once

#include <complex>

namespace kyvadlo::sim {

struct eigen2 {
    // |large| >= |small|; a complex pair is (re + i im, re - i im) with im >= 0.
    std::complex<double> large, small;
    double det = 0;        // a d - b c, to about an ulp (compensated)
    double half_trace = 0; // (a + d) / 2
    double disc = 0;       // ((a - d)/2)^2 + b c = half_trace^2 - det, to about an ulp
    // Bounds on each from the rounding of the matrix's own entries: a value within its bound
    // cannot be told from zero.
    double det_bound = 0, trace_bound = 0, disc_bound = 0;

    bool det_zero() const;
    bool trace_zero() const;
    bool disc_zero() const;
};

// [[a, b], [c, d]]: the small real root as det / large, never as a difference.
eigen2 eigenvalues2(double a, double b, double c, double d);

}  // namespace kyvadlo::sim
