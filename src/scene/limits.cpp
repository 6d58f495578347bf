#include "scene/limits.hpp"

#include "scene/scene.hpp"

#include <cmath>
#include <numbers>

namespace kyvadlo::scene {

double estimated_steps(const scene& sc, const panel_spec& p) {
    const sim::model& m = sc.model;
    const double l = m.is_double() ? m.l1 : m.l;
    const double period = 2 * std::numbers::pi * std::sqrt(l / m.g);
    auto work = [&](double trajectories, double seconds, double tol) {
        return trajectories * std::max(1.0, seconds / period) * 4 * std::pow(std::max(tol, 1e-16), -0.2);
    };
    switch (p.kind) {
    case panel_kind::phase_portrait: return p.trajectories ? work(double(p.starts.size()), p.duration, 1e-10) : 0;
    case panel_kind::flip_map: {
        return work(double(p.size) * p.size, p.t_max, p.tol);
    }
    case panel_kind::poincare: return work(p.count, p.duration, p.tol);
    // The variational method integrates 20 equations instead of 4.
    case panel_kind::lyapunov_energy: return 5 * work(p.count, p.duration, p.tol);
    case panel_kind::lyapunov_convergence: return 6 * work(1, p.duration, p.tol);
    case panel_kind::pendulum_motion:
    case panel_kind::phase_point:
    case panel_kind::double_motion: {
        const double seconds = double(sc.video.frames) * sc.video.fps_den / sc.video.fps_num;
        const double motions = double(p.motions.size()) + p.cloud_count + p.fan_count;
        return work(motions, seconds, 1e-10);
    }
    default: return 0;
    }
}

// Pixels a radian of angle moves on the finest panel: an angle axis's pixels per radian, or a
// pendulum's bob (the panel spans 2.24 reaches across).
double pixels_per_radian(const scene& sc) {
    const double px_w = sc.width_pt * sc.dpi / 72, px_h = sc.height_pt * sc.dpi / 72;
    double best = 0;
    for (const auto& p : sc.panels) {
        const double w = px_w * p.position[2], h = px_h * p.position[3];
        switch (p.kind) {
        case panel_kind::phase_portrait:
        case panel_kind::linearized_portrait:
        case panel_kind::phase_point:
        case panel_kind::poincare: best = std::max(best, w / (p.x.max - p.x.min)); break;
        case panel_kind::pendulum_motion:
        case panel_kind::double_motion: best = std::max(best, std::min(w, h) / 2.24); break;
        default: break;
        }
    }
    return best;
}

}  // namespace kyvadlo::scene
