#include "sim/exact_series.hpp"

#include "sim/elliptic.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kyvadlo::sim {

namespace {
constexpr long double pi_l = std::numbers::pi_v<long double>;
// The first harmonic steps in long double: its sine and cosine gain 2^-64 a step at most
// (the step's cos^2 + sin^2 is 1 to that), 1/64 of an ulp of double over 256 steps. The others
// step in double and lose up to an ulp a step: they are made afresh from the first every 32.
constexpr std::size_t anchor_every = 256;
constexpr std::size_t spread_every = 32;
constexpr std::size_t lanes = 4;
}  // namespace

std::optional<nome_series> nome_series_of(bool rotation, long double k, long double kp, long double scale,
                                          long double u0, std::size_t max_terms, double tail) {
    // pi / 2K = AGM(1, k') and q = exp(-pi K'/K) = exp(-pi AGM(1, k') / AGM(1, k)).
    const long double ak = agm(1.0L, kp), akp = agm(1.0L, k);
    const long double q = std::exp(-pi_l * ak / akp);
    nome_series s;
    s.secular = rotation;
    // theta = pi u / 2K in libration, pi u / K in rotation.
    const long double per_u = rotation ? 2.0L * ak : ak;
    s.rate = per_u * scale;
    s.phase = per_u * u0;
    // Harmonics until those left out add up to less than 2^-57 of the angle's scale (the first
    // coefficient, about phi0, in libration; pi, phi's scale in each turn, in rotation) or than
    // `tail`. For q up to 0.8 (32 harmonics leave out less than 1e-8 only below q = 0.6) each
    // coefficient is less than q times the one before (the ratio is q (2n-1)/(2n+1) (1 + q^(2n-1))
    // / (1 + q^(2n+1)) in libration, q n/(n+1) (1 + q^(2n)) / (1 + q^(2n+2)) in rotation), so
    // those from a_n on add up to less than a_n / (1 - q).
    long double p = rotation ? q : std::sqrt(q);  // q^n, or q^(n - 1/2)
    const long double scale_of_phi = rotation ? pi_l : 8.0L * p / (1.0L + q);
    const long double cut = std::max<long double>(std::ldexp(scale_of_phi, -57), tail);
    for (std::size_t n = 1;; ++n) {
        // 1 + q^(2n) and 1 + q^(2n-1): p^2 is q^(2n) in rotation, q^(2n-1) in libration.
        const long double m = rotation ? static_cast<long double>(n) : static_cast<long double>(2 * n - 1);
        const long double a = (rotation ? 4.0L : 8.0L) * p / (m * (1.0L + p * p));
        const long double rest = a / (1.0L - q);
        if (n > 1 && rest < cut) {
            s.tail = double(rest);
            break;
        }
        if (s.a.size() == max_terms) return std::nullopt;
        s.a.push_back(a);
        p *= q;  // the next power: q^(n+1), or q^(n+1/2)
    }
    return s;
}

series_samples::series_samples(const nome_series& s, long double h, double sign, long double offset)
    : rate_(s.rate), phase_(s.phase), step_(s.rate * h), h_(h), secular_(s.secular), rate_d_(double(s.rate)),
      sign_(sign), offset_(offset), tail_(s.tail) {
    const long double r2 = rate_ * rate_;
    a1_ = s.a.front();
    b1_ = double(a1_ * rate_);
    d1_ = double(-a1_ * r2);
    cs1_ = std::cos(step_);
    sn1_ = std::sin(step_);
    // Padded to whole lanes with harmonics that stay zero (a = 0: sine and cosine terms 0).
    rest_ = s.a.size() - 1;
    width_ = (rest_ + lanes - 1) / lanes * lanes;
    v_.assign(5 * width_, 0.0);
    for (std::size_t j = 0; j < rest_; ++j) {
        const long double m = s.harmonic(j + 1), a = s.a[j + 1];
        v_[j] = double(a);
        v_[width_ + j] = double(std::cos(m * step_));
        v_[2 * width_ + j] = double(std::sin(m * step_));
    }
}

void series_samples::anchor(double t) {
    anchor_t_ = t;
    count_ = 0;
    theta_ = rate_ * t + phase_;
    const long double r = std::remainder(theta_, 2.0L * pi_l);
    s1_ = std::sin(r);
    c1_ = std::cos(r);
}

void series_samples::spread() {
    // The other harmonics' sines and cosines from the first's, turned on by the spacing
    // between harmonics (theta in rotation, 2 theta in libration), in long double; kept
    // multiplied by their coefficients.
    const long double sd = secular_ ? s1_ : 2.0L * s1_ * c1_;
    const long double cd = secular_ ? c1_ : (c1_ - s1_) * (c1_ + s1_);
    long double s = s1_, c = c1_;
    const double* a = v_.data();
    double* as = v_.data() + 3 * width_;
    double* ac = v_.data() + 4 * width_;
    for (std::size_t j = 0; j < rest_; ++j) {
        const long double ns = s * cd + c * sd;
        c = c * cd - s * sd;
        s = ns;
        as[j] = a[j] * double(s);
        ac[j] = a[j] * double(c);
    }
}

template <class State>
void series_samples::fill(std::span<const double> times, std::span<State> out) {
    // The first harmonic's sine and cosine stay in registers from sample to sample.
    long double s1 = s1_, c1 = c1_;
    const long double cs1 = cs1_, sn1 = sn1_;
    const std::size_t n = width_;
    const double* cs = v_.data() + n;
    const double* sn = cs + n;
    double* as = v_.data() + 3 * n;  // a sin(m theta) and a cos(m theta), harmonic by harmonic
    double* ac = as + n;
    // The harmonics m of the second and later terms: 3, 5, 7, ... (libration), 2, 3, 4, ...
    const double m0 = secular_ ? 2.0 : 3.0, dm = secular_ ? 1.0 : 2.0;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double t = times[i];
        if (count_ % anchor_every == 0) {
            anchor(t);
            s1 = s1_;
            c1 = c1_;
        } else {
            const long double ns = s1 * cs1 + c1 * sn1;
            c1 = c1 * cs1 - s1 * sn1;
            s1 = ns;
        }
        if (count_ % spread_every == 0) {
            s1_ = s1;
            c1_ = c1;
            spread();
        } else {
            for (std::size_t j = 0; j < n; ++j) {
                const double ns = as[j] * cs[j] + ac[j] * sn[j];
                ac[j] = ac[j] * cs[j] - as[j] * sn[j];
                as[j] = ns;
            }
        }
        // Sums in lanes (a fixed order: the same bytes on every machine and thread count):
        // phi = sum a sin(m theta), its rate = rate sum m a cos(m theta), and its second
        // derivative = -rate^2 sum m^2 a sin(m theta), for the time's rounding below.
        double ps[lanes] = {}, vs[lanes] = {}, cv[lanes] = {};
        for (std::size_t j = 0; j < n; j += lanes)
            for (std::size_t l = 0; l < lanes; ++l) {
                const double m = m0 + dm * double(j + l);
                ps[l] += as[j + l];
                vs[l] += m * ac[j + l];
                cv[l] += m * m * as[j + l];
            }
        const double acc = (cv[0] + cv[1]) + (cv[2] + cv[3]);
        // The rate needs no more than double: its first term rounds c1 and b1 once each (in
        // long double, the energy's rounding stays as it is: 1.8e-14 at 170 deg, the sums of
        // the other harmonics' terms set it).
        double v = b1_ * double(c1) + rate_d_ * ((vs[0] + vs[1]) + (vs[2] + vs[3]));
        if (secular_) v += rate_d_;
        const double curve = d1_ * double(s1) - rate_d_ * rate_d_ * acc;
        // The stepped time is t0 + m h; the sample's own time differs by its rounding (a few
        // ulp of t): first-order corrections make it the sample's.
        const double dt = double(static_cast<long double>(t) - (anchor_t_ + h_ * static_cast<long double>(count_)));
        long double phi = a1_ * s1 + (((ps[0] + ps[1]) + (ps[2] + ps[3])) + v * dt);
        if (secular_) phi += theta_ + step_ * static_cast<long double>(count_);
        v += curve * dt;
        ++count_;
        out[i][0] = double(sign_ * phi + offset_);
        out[i][1] = sign_ * v;
    }
    s1_ = s1;
    c1_ = c1;
}

template void series_samples::fill(std::span<const double>, std::span<state2>);
template void series_samples::fill(std::span<const double>, std::span<state4>);

}  // namespace kyvadlo::sim
