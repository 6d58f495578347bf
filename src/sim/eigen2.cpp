#include "sim/eigen2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kyvadlo::sim {

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// x y - w exactly, for w = the rounded x y (fma gives the product's lost low part).
double product_error(double x, double y, double w) { return std::fma(x, y, -w); }

// The smallest power of two above |x| (1 for 0): dividing by it is exact.
int exponent_above(double x) { return x == 0.0 ? 0 : std::ilogb(x) + 1; }

}  // namespace

bool eigen2::det_zero() const { return std::fabs(det) <= det_bound; }
bool eigen2::trace_zero() const { return std::fabs(2.0 * half_trace) <= trace_bound; }
bool eigen2::disc_zero() const { return std::fabs(disc) <= disc_bound; }

eigen2 eigenvalues2(double a, double b, double c, double d) {
    eigen2 e;
    // Kahan's determinant: a d - b c with b c's rounding put back.
    const double bc = b * c;
    e.det = std::fma(a, d, -bc) - product_error(b, c, bc);
    // Halves first: a + d and a - d overflow for entries near the largest double.
    e.half_trace = 0.5 * a + 0.5 * d;
    const double p = 0.5 * a - 0.5 * d;
    // The discriminant p^2 + b c in units of sigma^2, sigma = 2^s: p^2 overflows from
    // |p| ~ 1.3e154 (damping c ~ 2.7e154) and underflows below 1e-154. b and c are taken to
    // mantissas in [0.5, 1) and their exponents added, so b c / sigma^2 is exact up to the one
    // rounding of the mantissas' product (put back as above); a term that underflows here is
    // below 2^-1074 next to one of order 1/4 (sigma is within 2 of the larger term's root).
    const int s = exponent_above(std::max(std::fabs(p), std::sqrt(std::fabs(b)) * std::sqrt(std::fabs(c))));
    e.sigma_exp = s;
    const double ps = std::ldexp(p, -s);
    double bcs = 0.0, bcs_err = 0.0;
    if (b != 0.0 && c != 0.0) {
        const int eb = exponent_above(b), ec = exponent_above(c);
        const double bm = std::ldexp(b, -eb), cm = std::ldexp(c, -ec), prod = bm * cm;
        bcs = std::ldexp(prod, eb + ec - 2 * s);
        bcs_err = std::ldexp(product_error(bm, cm, prod), eb + ec - 2 * s);
    }
    e.disc = std::fma(ps, ps, bcs) + bcs_err;
    // Each entry is known to a relative eps at best: the products and sums they form to as much.
    e.det_bound = 4.0 * eps * (std::fabs(a * d) + std::fabs(bc));
    e.trace_bound = 4.0 * eps * (std::fabs(a) + std::fabs(d));
    e.disc_size = ps * ps + std::fabs(bcs);
    e.disc_bound = 4.0 * eps * e.disc_size;

    const double root = std::ldexp(std::sqrt(std::fabs(e.disc)), s);  // sqrt of the discriminant
    if (e.disc >= 0.0) {
        const double large = e.half_trace + std::copysign(root, e.half_trace);  // no cancellation
        e.large = large;
        e.small = large == 0.0 ? 0.0 : e.det / large;
    } else {
        e.large = {e.half_trace, root};
        e.small = {e.half_trace, -root};
    }
    return e;
}

}  // namespace kyvadlo::sim
