#include "sim/exact_linear.hpp"

#include <cmath>
#include <limits>

namespace kyvadlo::sim {

namespace {

// C(t) = cosh(sqrt(d) t), S(t) = sinh(sqrt(d) t)/sqrt(d): power series in z = d t^2 for
// |z| <= 1, else the circular or hyperbolic functions.
void c_and_s(long double d, long double t, long double& C, long double& S) {
    const long double z = d * t * t;
    if (std::fabs(z) <= 1.0L) {
        long double tc = 1.0L, ts = 1.0L, sc = 1.0L, ss = 1.0L;
        for (int k = 1; k < 40; ++k) {
            tc *= z / static_cast<long double>((2 * k - 1) * (2 * k));
            ts *= z / static_cast<long double>((2 * k) * (2 * k + 1));
            sc += tc;
            ss += ts;
            if (std::fabs(tc) < std::numeric_limits<long double>::epsilon() * 1e-3L) break;
        }
        C = sc;
        S = t * ss;
    } else if (d < 0.0L) {
        const long double beta = std::sqrt(-d);
        C = std::cos(beta * t);
        S = std::sin(beta * t) / beta;
    } else {
        const long double beta = std::sqrt(d);
        C = std::cosh(beta * t);
        S = std::sinh(beta * t) / beta;
    }
}

}  // namespace

state2 linear_flow(const std::array<double, 4>& J, const state2& x0, double t_in) {
    using L = long double;
    const L a = J[0], b = J[1], c = J[2], d = J[3], t = t_in;
    const L tau = 0.5L * (a + d);
    const L disc = 0.25L * (a - d) * (a - d) + b * c;  // tau^2 - det, without cancellation
    L C, S;
    c_and_s(disc, t, C, S);
    const L e = std::exp(tau * t);
    const L y0 = (a - tau) * x0[0] + b * x0[1], y1 = c * x0[0] + (d - tau) * x0[1];
    return {double(e * (C * x0[0] + S * y0)), double(e * (C * x0[1] + S * y1))};
}

state2 linear_exact(double w2_in, double c_in, double phi0_in, double v0_in, double t_in) {
    using L = long double;
    const L w2 = w2_in, w = std::sqrt(w2), a = 0.5L * L(c_in), phi0 = phi0_in, v0 = v0_in, t = t_in;
    const L d = (a - w) * (a + w);
    const L z = d * t * t;

    if (std::fabs(z) <= 1.0L || d < 0.0L) {
        L C, S;
        c_and_s(d, t, C, S);
        const L e = std::exp(-a * t);
        const L phi = e * (phi0 * C + (v0 + a * phi0) * S);
        const L v = e * (v0 * C - (w2 * phi0 + a * v0) * S);
        return {double(phi), double(v)};
    }
    // Over-damped, sqrt(d) t > 1: two decaying real modes.
    const L beta = std::sqrt(d);
    const L l1 = -w2 / (a + beta);  // slow mode, = -a + beta without cancellation
    const L l2 = -(a + beta);       // fast mode
    const L A = (v0 - l2 * phi0) / (2.0L * beta);
    const L B = (l1 * phi0 - v0) / (2.0L * beta);
    const L e1 = std::exp(l1 * t), e2 = std::exp(l2 * t);
    return {double(A * e1 + B * e2), double(l1 * A * e1 + l2 * B * e2)};
}

}  // namespace kyvadlo::sim
