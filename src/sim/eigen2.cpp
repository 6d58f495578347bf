#include "sim/eigen2.hpp"

#include <cmath>
#include <limits>

namespace kyvadlo::sim {

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// x y - w exactly, for w = the rounded x y (fma gives the product's lost low part).
double product_error(double x, double y, double w) { return std::fma(x, y, -w); }

}  // namespace

bool eigen2::det_zero() const { return std::fabs(det) <= det_bound; }
bool eigen2::trace_zero() const { return std::fabs(2.0 * half_trace) <= trace_bound; }
bool eigen2::disc_zero() const { return std::fabs(disc) <= disc_bound; }

eigen2 eigenvalues2(double a, double b, double c, double d) {
    eigen2 e;
    // Kahan's determinant: a d - b c with b c's rounding put back.
    const double bc = b * c;
    e.det = std::fma(a, d, -bc) - product_error(b, c, bc);
    e.half_trace = 0.5 * (a + d);
    const double p = 0.5 * (a - d);
    e.disc = std::fma(p, p, bc) + product_error(b, c, bc);
    // Each entry is known to a relative eps at best: the products and sums they form to as much.
    e.det_bound = 4.0 * eps * (std::fabs(a * d) + std::fabs(bc));
    e.trace_bound = 4.0 * eps * (std::fabs(a) + std::fabs(d));
    e.disc_bound = 4.0 * eps * (p * p + std::fabs(bc));

    if (e.disc >= 0.0) {
        const double s = std::sqrt(e.disc);
        const double large = e.half_trace + std::copysign(s, e.half_trace);  // no cancellation
        e.large = large;
        e.small = large == 0.0 ? 0.0 : e.det / large;
    } else {
        const double im = std::sqrt(-e.disc);
        e.large = {e.half_trace, im};
        e.small = {e.half_trace, -im};
    }
    return e;
}

}  // namespace kyvadlo::sim
