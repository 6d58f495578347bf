#include "sim/exact_simple.hpp"

#include "sim/elliptic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace kyvadlo::sim {

namespace {
constexpr long double pi_l = std::numbers::pi_v<long double>;
constexpr long double eps_l = std::numeric_limits<long double>::epsilon();
// The bound on phi's error that one addition-theorem step adds is this over dn (a few roundings
// of sn and cn, times 2 for phi's rate in u), and stepping stops before the sum passes a
// sixteenth of a double's rounding of an angle near pi.
constexpr long double drift_per_step = 8.0L * eps_l;
constexpr long double drift_limit = 0x1p-52L * 3.0L / 16.0L;
}

simple_exact::simple_exact(double w2, double phi0_in, double v0_in)
    : w_(std::sqrt(static_cast<long double>(w2))) {
    start_.phi0 = phi0_in;
    start_.dphi0 = v0_in;
    // Take phi0 to (-pi, pi]; the removed multiple of 2 pi is added back to every result.
    long double phi0 = phi0_in;
    offset_ = 2.0L * pi_l * std::nearbyint(phi0 / (2.0L * pi_l));
    phi0 -= offset_;
    phi0r_ = phi0;
    const long double v0 = v0_in;
    const long double s = std::sin(0.5L * phi0), c = std::cos(0.5L * phi0);  // c >= 0
    const long double p = v0 / (2.0L * w_);
    // k'^2 = 1 - k^2 = c^2 - v0^2 / (4 w^2), formed as (4 w^2 c^2 - v0^2) / (4 w^2) with v0^2
    // split exactly into two doubles: launched from the bottom (c = 1, 4 w^2 exact) it keeps
    // full relative accuracy at any distance from the separatrix speed, where forming p first
    // left k'^2 to within eps / k'^2 (3e-3 of phi after 100 s at 1 ulp from it).
    const double sq_hi = v0_in * v0_in, sq_lo = std::fma(v0_in, v0_in, -sq_hi);
    const long double four_w2 = 4.0L * static_cast<long double>(w2);
    const long double q = ((four_w2 * c * c - sq_hi) - sq_lo) / four_w2;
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

std::vector<state2> simple_exact::at(std::span<const double> times) const {
    std::vector<state2> out(times.size());
    fill(times, std::span<state2>(out));
    return out;
}

template <class State>
void simple_exact::fill(std::span<const double> times, std::span<State> out) const {
    const std::size_t n = times.size();
    // Equally spaced (to 1e-12 relative: the times' own rounding is far below that)?
    const double h = n >= 3 ? times[1] - times[0] : 0.0;
    bool equal = h > 0.0;
    for (std::size_t i = 2; i < n && equal; ++i)
        equal = std::fabs(times[i] - times[0] - h * double(i)) <= 1e-12 * (1.0 + std::fabs(times[i]));
    if (!equal) {
        for (std::size_t i = 0; i < n; ++i) {
            const state2 x = at(times[i]);
            out[i][0] = x[0];
            out[i][1] = x[1];
        }
        return;
    }
    simple_exact_samples(*this, static_cast<long double>(times[1]) - times[0]).fill(times, out);
}

template void simple_exact::fill(std::span<const double>, std::span<state2>) const;
template void simple_exact::fill(std::span<const double>, std::span<state4>) const;

template <class State>
void simple_exact_samples::fill(std::span<const double> times, std::span<State> out) {
    if (auto* s = std::get_if<series_samples>(&steps_)) {
        s->fill(times, out);
        return;
    }
    for (std::size_t i = 0; i < times.size(); ++i) {
        const state2 x = next(times[i]);
        out[i][0] = x[0];
        out[i][1] = x[1];
    }
}

template void simple_exact_samples::fill(std::span<const double>, std::span<state2>);
template void simple_exact_samples::fill(std::span<const double>, std::span<state4>);

simple_exact_samples::simple_exact_samples(const simple_exact& e, long double h, double tail, std::size_t max_harmonics)
    : e_(&e), h_(h) {
    // A motion that moves (not at rest, not balanced at the top, not on the separatrix) and a
    // step forward can be stepped; anything else is evaluated sample by sample.
    if (!(e.jac_ && h_ > 0.0L && (e.regime_ == motion_regime::rotation || e.kp_ > 0.0L))) return;
    // Away from the separatrix, the nome series (exact_series.hpp).
    if (max_harmonics > 0) {
        if (auto s = nome_series_of(e.regime_ == motion_regime::rotation, e.k_, e.kp_, e.scale_, e.u0_, max_harmonics, tail)) {
            steps_.emplace<series_samples>(*s, h_, double(e.sign_), e.offset_);
            return;
        }
    }
    // By the addition theorems: steps of half a quarter period or of u = 1 and more gain nothing
    // (and am's unwrapping by the first-order prediction needs small ones).
    if (e.scale_ * h_ < std::min(1.0L, 0.5L * e.jac_->quarter_period())) {
        // The step's values in long double: every sample of a block builds on them.
        theorem_steps& st = steps_.emplace<theorem_steps>();
        st.d = e.jac_->at_precise(e.scale_ * h_);
        st.cd = st.d.cn * st.d.dn;
        st.sd = st.d.sn * st.d.dn;
        st.k2 = e.k_ * e.k_;
        st.kp2 = e.kp_ * e.kp_;
    }
}

state2 simple_exact_samples::next(double t) {
    if (auto* s = std::get_if<series_samples>(&steps_)) {
        state2 x;
        s->fill(std::span<const double>(&t, 1), std::span<state2>(&x, 1));
        return x;
    }
    if (auto* st = std::get_if<theorem_steps>(&steps_)) return next_by_theorems(*st, t);
    return e_->at(t);
}

state2 simple_exact_samples::next_by_theorems(theorem_steps& st, double t) const {
    const simple_exact& e = *e_;
    constexpr std::size_t block = 32;
    if (st.count % block != 0) {
        // sn, cn, dn of u + h from those of u and h (the addition theorems), put back onto
        // sn^2 + cn^2 = 1: off it, errors grow from step to step (by 10x in three steps of
        // u = 1.3 at 170 deg without this). The theorems' common denominator
        // 1 - k^2 sn^2(u) sn^2(h) is the length of the numerators' vector, so that one
        // normalisation divides by both. dn then from cn (stable near u = K).
        jacobi_values& j = st.j;
        const long double dn_before = j.dn;
        const long double predicted = j.am + e.scale_ * h_ * j.dn;  // am grows at the rate dn
        const long double sn = j.sn * st.cd + st.d.sn * j.cn * j.dn;
        const long double cn = j.cn * st.d.cn - j.sn * st.sd * j.dn;
        const long double inv = 1.0L / std::sqrt(sn * sn + cn * cn);
        j.sn = sn * inv;
        j.cn = cn * inv;
        j.dn = std::sqrt(st.kp2 + st.k2 * j.cn * j.cn);
        if (e.regime_ == motion_regime::rotation) {  // am, the angle itself, only here
            // The turn count from the prediction (a double holds it exactly, and truncating
            // after adding 1/2 is cheap where nearbyintl saves and restores the FPU state).
            const long double p = std::atan2(double(sn), double(cn));
            const double turns = double((predicted - p) / (2.0L * pi_l));
            const double n = double(static_cast<long long>(turns + (turns >= 0.0 ? 0.5 : -0.5)));
            j.am = p + 2.0L * pi_l * n;
        }
        // A step's rounding moves (sn, cn) along the circle by a few eps, which is a shift of
        // the phase u by that over dn (the speed of (sn, cn) in u), and phi moves by at most
        // twice the phase: near the top (dn -> k' -> 0 at the separatrix) one step can cost
        // more than the whole angle's rounding. The shifts' bound is summed, and the sample is
        // evaluated afresh before it passes a fraction of the angle's rounding.
        st.drift += drift_per_step / std::min(dn_before, j.dn);
    }
    if (st.count % block == 0 || st.drift > drift_limit) {
        // Anchored afresh every 32 samples, and wherever the stepping's bound says so.
        st.anchor_t = t;
        st.count = 0;
        st.drift = 0.0L;
        st.j = e.jac_->at(e.scale_ * st.anchor_t + e.u0_);
    }
    const jacobi_values& j = st.j;
    long double phi, v, sin_phi;
    if (e.regime_ == motion_regime::libration) {
        phi = 2.0L * std::atan2(double(e.k_ * j.sn), double(j.dn));
        v = 2.0L * e.kk_ * e.w_ * j.cn;
        sin_phi = 2.0L * e.k_ * j.sn * j.dn;  // sin(phi/2) = k sn, cos(phi/2) = dn
    } else {
        phi = e.sign_ * 2.0L * j.am;
        v = e.sign_ * 2.0L * e.kk_ * e.w_ * j.dn;
        sin_phi = e.sign_ * 2.0L * j.sn * j.cn;  // phi/2 = am: sin = sn, cos = cn
    }
    // The stepped time is t0 + m h; the sample's own time differs by its rounding (an ulp of
    // t, v dt ~ 1e-14 rad): first-order corrections make it the sample's.
    const long double dt = static_cast<long double>(t) - (st.anchor_t + h_ * static_cast<long double>(st.count));
    if (dt != 0.0L) {
        phi += v * dt;
        v -= e.w_ * e.w_ * sin_phi * dt;
    }
    ++st.count;
    return {double(phi + e.offset_), double(v)};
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
