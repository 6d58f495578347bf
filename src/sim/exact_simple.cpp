#include "sim/exact_simple.hpp"

#include "sim/elliptic.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace kyvadlo::sim {

namespace {
constexpr long double pi_l = std::numbers::pi_v<long double>;
}

simple_exact::simple_exact(double w2, double phi0_in, double v0_in)
    : w_(std::sqrt(static_cast<long double>(w2))) {
    // Take phi0 to (-pi, pi]; the removed multiple of 2 pi is added back to every result.
    long double phi0 = phi0_in;
    offset_ = 2.0L * pi_l * std::nearbyint(phi0 / (2.0L * pi_l));
    phi0 -= offset_;
    phi0r_ = phi0;
    const long double v0 = v0_in;
    const long double s = std::sin(0.5L * phi0), c = std::cos(0.5L * phi0);  // c >= 0
    const long double p = v0 / (2.0L * w_);
    const long double q = (c - std::fabs(p)) * (c + std::fabs(p));  // k'^2 = 1 - k^2
    const long double k2 = s * s + p * p;

    if (q > 0.0L || (q == 0.0L && v0 == 0.0L)) {
        regime_ = motion_regime::libration;
        k_ = std::sqrt(k2);
        kp_ = std::sqrt(q);
        kk_ = k_;
        scale_ = w_;
        // sn(u0) = s/k, cn(u0) = p/k.
        u0_ = k_ == 0.0L ? 0.0L : ellint_f(s, p, kp_);
        if (k_ > 0.0L && kp_ > 0.0L) jac_.emplace(k_, kp_);
    } else if (q < 0.0L) {
        regime_ = motion_regime::rotation;
        sign_ = v0 > 0.0L ? 1.0L : -1.0L;
        kk_ = std::sqrt(k2);
        k_ = 1.0L / kk_;                     // modulus 1/k < 1
        kp_ = std::sqrt(-q) / kk_;           // sqrt(1 - 1/k^2) = sqrt(k^2 - 1)/k
        scale_ = kk_ * w_;
        u0_ = ellint_f(sign_ * s, c, kp_);  // am(u0) = psi0/2, psi = sign * phi
        jac_.emplace(k_, kp_);
    } else {
        regime_ = motion_regime::separatrix;
        sign_ = v0 > 0.0L ? 1.0L : -1.0L;
        kk_ = 1.0L;
        scale_ = w_;
        u0_ = std::asinh(std::tan(0.5L * sign_ * phi0));  // gd^-1(psi0/2)
    }
}

state2 simple_exact::at(double t_in) const {
    const long double u = scale_ * t_in + u0_;
    long double phi = 0.0L, v = 0.0L;
    switch (regime_) {
    case motion_regime::libration: {
        if (k_ == 0.0L) break;  // at rest at the bottom
        if (kp_ == 0.0L) {      // at rest exactly at the top: the inverted equilibrium
            phi = phi0r_;
            break;
        }
        const jacobi_values j = jac_->at(u);
        phi = 2.0L * std::atan2(k_ * j.sn, j.dn);
        v = 2.0L * kk_ * w_ * j.cn;
        break;
    }
    case motion_regime::rotation: {
        const jacobi_values j = jac_->at(u);
        phi = sign_ * 2.0L * j.am;
        v = sign_ * 2.0L * kk_ * w_ * j.dn;
        break;
    }
    case motion_regime::separatrix:
        phi = sign_ * 4.0L * std::atan(std::tanh(0.5L * u));
        v = sign_ * 2.0L * w_ / std::cosh(u);
        break;
    }
    return {double(phi + offset_), double(v)};
}

double simple_exact::period() const {
    switch (regime_) {
    case motion_regime::libration: return double(4.0L * ellint_k_from_kp(kp_) / w_);
    case motion_regime::rotation: return double(2.0L * ellint_k_from_kp(kp_) / scale_);
    case motion_regime::separatrix: return std::numeric_limits<double>::infinity();
    }
    return 0.0;
}

}  // namespace kyvadlo::sim
