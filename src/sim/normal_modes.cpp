#include "sim/normal_modes.hpp"

#include "core/error.hpp"

#include <cmath>
#include <numbers>

namespace kyvadlo::sim {

std::array<double, 2> rest_mode_roots(const model& m, double cos_phi, double cos_gamma) {
    // In long double, whose range holds the products below (g^2 m l overflows a double from
    // g ~ 1e100 with large masses); the roots themselves are within validate's ranges.
    using L = long double;
    const L m1 = m.m1, m2 = m.m2, l1 = m.l1, l2 = m.l2, g = m.g;
    // det(K - lambda M) = 0 divided by m2 l1 l2 (det M = m1 m2 l1^2 l2^2 at rest, whatever the
    // signs):  a lambda^2 + b lambda + c = 0.
    const L s = L(cos_phi) * cos_gamma;
    const L a = m1 * l1 * l2;
    const L b = -(m1 + m2) * g * (l2 * cos_phi + l1 * cos_gamma);
    const L c = (m1 + m2) * g * g * s;
    // b^2 - 4ac = (m1+m2) g^2 [(m1+m2)(l2 cos_phi + l1 cos_gamma)^2 - 4 m1 l1 l2 s], written to
    // avoid cancellation as (m1+m2) g^2 [m1 (l1 - s l2)^2 + m2 (l2 cos_phi + l1 cos_gamma)^2].
    const L u = l1 - s * l2, v = l2 * cos_phi + l1 * cos_gamma;
    const L disc = (m1 + m2) * g * g * (m1 * u * u + m2 * v * v);
    const L q = -0.5L * (b + std::copysign(std::sqrt(disc), b));  // no cancellation
    const double r1 = double(q / a), r2 = double(c / q);
    return {std::fmin(r1, r2), std::fmax(r1, r2)};
}

double_modes normal_modes(const model& m) {
    if (!m.is_double()) throw usage_error("normal modes exist for the double pendulum only");
    validate(m);
    constexpr double pi = std::numbers::pi;
    const double m1 = m.m1, m2 = m.m2, l1 = m.l1, l2 = m.l2, g = m.g;
    const auto [lam_slow, lam_fast] = rest_mode_roots(m, 1.0, 1.0);
    auto mode = [&](double lam) {
        normal_mode md;
        md.omega = std::sqrt(lam);
        md.period = 2.0 * pi / md.omega;
        md.shape = double((static_cast<long double>(m1) + m2) * (g - lam * l1) / (static_cast<long double>(lam) * m2 * l2));
        return md;
    };
    double_modes out;
    out.in_phase = mode(lam_slow);
    out.anti_phase = mode(lam_fast);
    out.t1_pook = 2.0 * pi * std::sqrt(0.5 * l1 + 0.5 * l2) * std::sqrt(2.0 / g);  // l1 + l2 may overflow
    out.t2_pook = pi * std::sqrt(m1 / m2) * std::sqrt(0.5 * l1 + 0.5 * l2) * std::sqrt(2.0 / g);
    return out;
}

}  // namespace kyvadlo::sim
