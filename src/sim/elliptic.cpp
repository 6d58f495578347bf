#include "sim/elliptic.hpp"

#include <boost/math/special_functions/ellint_rf.hpp>

#include <cmath>
#include <limits>
#include <numbers>

namespace kyvadlo::sim {

namespace {
constexpr long double pi_l = std::numbers::pi_v<long double>;
constexpr long double eps_l = std::numeric_limits<long double>::epsilon();
constexpr int max_agm_steps = 64;
}  // namespace

long double agm(long double a, long double b) {
    for (int i = 0; i < max_agm_steps && std::fabs(a - b) > eps_l * a; ++i) {
        const long double an = 0.5L * (a + b);
        b = std::sqrt(a * b);
        a = an;
    }
    return 0.5L * (a + b);
}

long double ellint_k_from_kp(long double kp) { return pi_l / (2.0L * agm(1.0L, kp)); }

long double ellint_f(long double s, long double c, long double kp) {
    const long double r = std::hypot(s, c);
    s /= r;
    c /= r;
    // Past the quarter period, reflect: F(pi - a) = 2K - F(a).
    if (c < 0.0L) return std::copysign(2.0L * ellint_k_from_kp(kp), s) - ellint_f(s, -c, kp);
    // F = sin a R_F(cos^2 a, 1 - k^2 sin^2 a, 1) with 1 - k^2 sin^2 a = cos^2 a + k'^2 sin^2 a:
    // every argument keeps its relative accuracy as k -> 1 and a -> pi/2.
    return s * boost::math::ellint_rf(c * c, c * c + kp * kp * s * s, 1.0L);
}

jacobi_values jacobi(long double u, long double k, long double kp) {
    // Descending Landen sequence a_n, c_n (Abramowitz & Stegun 16.4), with c_n formed as
    // c_{n-1}^2 / (4 a_n) rather than (a_{n-1} - b_{n-1}) / 2 to avoid cancellation.
    long double a[max_agm_steps + 1], c[max_agm_steps + 1];
    a[0] = 1.0L;
    c[0] = k;
    long double b = kp;
    int n = 0;
    while (n < max_agm_steps && c[n] > eps_l * a[n]) {
        const long double an = 0.5L * (a[n] + b);
        c[n + 1] = c[n] * c[n] / (4.0L * an);
        b = std::sqrt(a[n] * b);
        a[n + 1] = an;
        ++n;
    }
    // Reduce u by the half period 2K: am(u + 2K) = am(u) + pi; 2K = pi / a_N.
    const long double two_k = pi_l / a[n];
    const long double m = std::nearbyint(u / two_k);
    const long double r = u - m * two_k;

    long double phi = std::ldexp(a[n] * r, n);
    for (int i = n; i > 0; --i) phi = 0.5L * (phi + std::asin(c[i] / a[i] * std::sin(phi)));

    jacobi_values out;
    const long double sign = std::fmod(m, 2.0L) == 0.0L ? 1.0L : -1.0L;
    out.am = phi + m * pi_l;
    out.sn = sign * std::sin(phi);
    out.cn = sign * std::cos(phi);
    out.dn = std::sqrt(kp * kp + k * k * out.cn * out.cn);
    return out;
}

}  // namespace kyvadlo::sim
