#include "scene/limits.hpp"

#include "scene/panels/panel_unit.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kyvadlo::scene {

double integration_work(const scene& sc, double trajectories, double seconds, double tol) {
    const sim::model& m = sc.model;
    const double l = m.is_double() ? m.l1 : m.l;
    const double period = 2 * std::numbers::pi * std::sqrt(l / m.g);
    return trajectories * std::max(1.0, seconds / period) * 4 * std::pow(std::max(tol, 1e-16), -0.2);
}

double estimated_steps(const scene& sc, const panel_spec& p) {
    const auto& u = unit_of(p.kind);
    return u.steps ? u.steps(sc, p) : 0;
}

// Pixels a radian of angle moves on the finest panel.
double pixels_per_radian(const scene& sc) {
    const double px_w = sc.width_pt * sc.dpi / 72, px_h = sc.height_pt * sc.dpi / 72;
    double best = 0;
    for (const auto& p : sc.panels) {
        const auto& u = unit_of(p.kind);
        if (u.pixels_per_radian) best = std::max(best, u.pixels_per_radian(p, px_w * p.position[2], px_h * p.position[3]));
    }
    return best;
}

}  // namespace kyvadlo::scene
