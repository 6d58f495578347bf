#include "sim/normal_modes.hpp"

#include "core/error.hpp"

#include <cmath>
#include <numbers>

namespace kyvadlo::sim {

double_modes normal_modes(const model& m) {
    if (!m.is_double()) throw usage_error("normal modes exist for the double pendulum only");
    validate(m);
    constexpr double pi = std::numbers::pi;
    const double m1 = m.m1, m2 = m.m2, l1 = m.l1, l2 = m.l2, g = m.g;
    // det(K - lambda M) = 0 divided by m2 l1 l2:  a lambda^2 + b lambda + c = 0.
    const double a = m1 * l1 * l2;
    const double b = -(m1 + m2) * g * (l1 + l2);
    const double c = (m1 + m2) * g * g;
    // b^2 - 4ac = (m1+m2) g^2 [(m1+m2)(l1+l2)^2 - 4 m1 l1 l2] > 0; written to avoid cancellation:
    // (m1+m2)(l1+l2)^2 - 4 m1 l1 l2 = m1 (l1-l2)^2 + m2 (l1+l2)^2.
    const double disc = (m1 + m2) * g * g * (m1 * (l1 - l2) * (l1 - l2) + m2 * (l1 + l2) * (l1 + l2));
    const double q = 0.5 * (-b + std::sqrt(disc));  // -b > 0: no cancellation
    const double lam_fast = q / a, lam_slow = c / q;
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
