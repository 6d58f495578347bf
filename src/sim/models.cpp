#include "sim/models.hpp"

namespace kyvadlo::sim {

double energy(const model& m, const state4& x) {
    const double phi = x[0], v = x[1];
    switch (m.kind) {
    case model_kind::linear:
    case model_kind::linear_damped:
    case model_kind::linear_driven: {
        const double w2 = m.g / m.l;
        return 0.5 * v * v + 0.5 * w2 * phi * phi - w2;
    }
    case model_kind::simple:
    case model_kind::damped:
    case model_kind::driven: return 0.5 * v * v - (m.g / m.l) * std::cos(phi);
    case model_kind::double_pendulum: {
        const double gam = x[2], w = x[3];
        const double kinetic = 0.5 * (m.m1 + m.m2) * m.l1 * m.l1 * v * v +
                               0.5 * m.m2 * m.l2 * m.l2 * w * w +
                               m.m2 * m.l1 * m.l2 * v * w * std::cos(phi - gam);
        const double potential =
            -(m.m1 + m.m2) * m.g * m.l1 * std::cos(phi) - m.m2 * m.g * m.l2 * std::cos(gam);
        return kinetic + potential;
    }
    }
    return 0.0;
}

double energy_above_minimum(const model& m, const state4& x) {
    const double phi = x[0], v = x[1];
    const auto versine = [](double a) { return 2 * std::pow(std::sin(0.5 * a), 2); };  // 1 − cos a
    switch (m.kind) {
    case model_kind::linear:
    case model_kind::linear_damped:
    case model_kind::linear_driven: return 0.5 * v * v + 0.5 * (m.g / m.l) * phi * phi;
    case model_kind::simple:
    case model_kind::damped:
    case model_kind::driven: return 0.5 * v * v + (m.g / m.l) * versine(phi);
    case model_kind::double_pendulum: {
        const double gam = x[2], w = x[3];
        // The kinetic energy as in energy(): a positive-definite form in (v, w).
        const double kinetic = 0.5 * (m.m1 + m.m2) * m.l1 * m.l1 * v * v + 0.5 * m.m2 * m.l2 * m.l2 * w * w +
                               m.m2 * m.l1 * m.l2 * v * w * std::cos(phi - gam);
        return kinetic + (m.m1 + m.m2) * m.g * m.l1 * versine(phi) + m.m2 * m.g * m.l2 * versine(gam);
    }
    }
    return 0.0;
}

}  // namespace kyvadlo::sim
