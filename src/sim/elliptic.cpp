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

quarter_periods quarter_periods_of(long double k, long double kp) {
    const long double K = ellint_k_from_kp(kp);
    if (k == 0.0L) return {K, std::numeric_limits<long double>::infinity(), 0.0L};
    // K'/K = AGM(1, k') / AGM(1, k): the same AGMs, no division of two large numbers.
    return {K, ellint_k_from_kp(k), std::exp(-pi_l * agm(1.0L, kp) / agm(1.0L, k))};
}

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

jacobi_elliptic::jacobi_elliptic(long double k, long double kp) : k_(k), kp_(kp) {
    // Descending Landen sequence a_n, c_n (Abramowitz & Stegun 16.4), with c_n formed as
    // c_{n-1}^2 / (4 a_n) rather than (a_{n-1} - b_{n-1}) / 2 to avoid cancellation.
    long double a = 1.0L, c = k, b = kp;
    ratio_.push_back(c);
    while (n_ < max_steps && c > eps_l * a) {
        const long double an = 0.5L * (a + b);
        c = c * c / (4.0L * an);
        b = std::sqrt(a * b);
        a = an;
        ratio_.push_back(c / a);
        ++n_;
    }
    scale_ = std::ldexp(a, n_);
    quarter_ = pi_l / (2.0L * a);
    // Away from the separatrix the descent loses nothing in double, at a fraction of the cost;
    // near it (c_n / a_n close to 1 in the first steps) it needs the long double.
    fast_ = kp >= 1e-2L;
    separatrix_ = kp <= 1e-9L;
}

jacobi_elliptic::reduced jacobi_elliptic::reduce(long double u) const {
    // Reduce u by the half period 2K: am(u + 2K) = am(u) + pi, sn and cn change sign. In long
    // double, so many periods cost no accuracy. rintl, not nearbyintl: the same in the default
    // rounding mode, without saving and restoring the floating-point environment (which made
    // nearbyintl a third of a stepped rotation's time); the parity likewise from an integer.
    reduced out;
    out.m = std::rint(u / (2.0L * quarter_));
    out.r = u - out.m * 2.0L * quarter_;
    const bool odd = std::fabs(out.m) < 0x1p62L ? (static_cast<long long>(out.m) & 1) != 0
                                                : std::fmod(out.m, 2.0L) != 0.0L;
    out.sign = odd ? -1.0L : 1.0L;
    return out;
}

// Within 1e-9 of k = 1 the descent's first steps are nearly singular (asin of 1 - O(k') with
// k' ~ 1e-16 loses 7 digits at 180 deg - 1 ulp). There the expansion in k'^2 about the
// separatrix (DLMF 22.10.ii) holds on |z| <= K/2, its next term below k'^4 cosh^4 z <= k'^2,
// and Jacobi's quarter-period shift (DLMF 22.4.iii) reaches the rest, keeping dn and cn to full
// relative accuracy near the top where they are ~k':
//   sn(z +- K) = +-cn z / dn z,  cn(z +- K) = -+k' sn z / dn z,  dn(z +- K) = k' / dn z.
jacobi_values jacobi_elliptic::near_separatrix(long double m, long double r, long double sign) const {
    const bool shifted = std::fabs(r) > 0.5L * quarter_;
    const long double z = shifted ? r - std::copysign(quarter_, r) : r;
    // One exponential for all three where sinh does not cancel (sh ch - z cancels anyway).
    long double ch, sh;
    if (std::fabs(z) < 0.5L) {
        ch = std::cosh(z);
        sh = std::sinh(z);
    } else {
        const long double e = std::exp(z), ie = 1.0L / e;
        ch = 0.5L * (e + ie);
        sh = 0.5L * (e - ie);
    }
    const long double sech = 1.0L / ch, th = sh * sech;
    const long double q = 0.25L * kp_ * kp_;
    const long double sn = th + q * (sh * ch - z) * sech * sech;
    const long double cn = sech - q * (sh * ch - z) * th * sech;
    const long double dn = sech + q * (sh * ch + z) * th * sech;
    jacobi_values out;
    if (shifted) {
        const long double side = r > 0.0L ? 1.0L : -1.0L;  // r = z + side K
        out.sn = side * cn / dn;
        out.cn = -side * kp_ * sn / dn;
        out.dn = kp_ / dn;
    } else {
        out.sn = sn;
        out.cn = cn;
        out.dn = dn;
    }
    out.am = std::atan2(out.sn, out.cn) + m * pi_l;  // cn >= 0 on |r| <= K
    out.sn *= sign;
    out.cn *= sign;
    return out;
}

jacobi_values jacobi_elliptic::at_precise(long double u) const {
    const auto [m, r, sign] = reduce(u);
    if (separatrix_) return near_separatrix(m, r, sign);
    long double phi = scale_ * r;
    for (int i = n_; i > 0; --i) phi = 0.5L * (phi + std::asin(ratio_[i] * std::sin(phi)));
    jacobi_values out;
    out.am = phi + m * pi_l;
    out.sn = sign * std::sin(phi);
    out.cn = sign * std::cos(phi);
    out.dn = std::sqrt(kp_ * kp_ + k_ * k_ * out.cn * out.cn);
    return out;
}

jacobi_values jacobi_elliptic::at(long double u) const {
    const auto [m, r, sign] = reduce(u);
    if (separatrix_) return near_separatrix(m, r, sign);
    jacobi_values out;
    if (fast_) {
        double p = double(scale_ * r);
        for (int i = n_; i > 0; --i) p = 0.5 * (p + std::asin(double(ratio_[i]) * std::sin(p)));
        const double cn = std::cos(p), kd = double(k_), kpd = double(kp_);
        out.am = p + m * pi_l;
        out.sn = sign * std::sin(p);
        out.cn = sign * cn;
        out.dn = std::sqrt(kpd * kpd + kd * kd * cn * cn);
        return out;
    }
    long double phi = scale_ * r;
    for (int i = n_; i > 0; --i) phi = 0.5L * (phi + std::asin(ratio_[i] * std::sin(phi)));
    out.am = phi + m * pi_l;
    out.sn = sign * std::sin(phi);
    out.cn = sign * std::cos(phi);
    out.dn = std::sqrt(kp_ * kp_ + k_ * k_ * out.cn * out.cn);
    return out;
}

}  // namespace kyvadlo::sim
