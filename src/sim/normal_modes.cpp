#include "sim/normal_modes.hpp"

#include "core/error.hpp"

#include <cmath>
#include <numbers>

namespace kyvadlo::sim {

std::array<double, 2> rest_mode_roots(const model& m, double cos_phi, double cos_gamma) {
    const double m1 = m.m1, m2 = m.m2, l1 = m.l1, l2 = m.l2, g = m.g;
    // det(K - lambda M) = 0 divided by m2 l1 l2 (det M = m1 m2 l1^2 l2^2 at rest, whatever the
    // signs):  a lambda^2 + b lambda + c = 0.
    const double s = cos_phi * cos_gamma;
    const double a = m1 * l1 * l2;
    const double b = -(m1 + m2) * g * (l2 * cos_phi + l1 * cos_gamma);
    const double c = (m1 + m2) * g * g * s;
    // b^2 - 4ac = (m1+m2) g^2 [(m1+m2)(l2 cos_phi + l1 cos_gamma)^2 - 4 m1 l1 l2 s], written to
    // avoid cancellation as (m1+m2) g^2 [m1 (l1 - s l2)^2 + m2 (l2 cos_phi + l1 cos_gamma)^2].
    const double u = l1 - s * l2, v = l2 * cos_phi + l1 * cos_gamma;
    const double disc = (m1 + m2) * g * g * (m1 * u * u + m2 * v * v);
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // no cancellation
    const double r1 = q / a, r2 = c / q;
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
        md.shape = (m1 + m2) * (g - lam * l1) / (lam * m2 * l2);
        return md;
    };
    double_modes out;
    out.in_phase = mode(lam_slow);
    out.anti_phase = mode(lam_fast);
    out.t1_pook = 2.0 * pi * std::sqrt((l1 + l2) / g);
    out.t2_pook = pi * std::sqrt(m1 * (l1 + l2) / (m2 * g));
    return out;
}

}  // namespace kyvadlo::sim
