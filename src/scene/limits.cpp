#include "scene/limits.hpp"

#include "core/error.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene {

double trajectory_steps(double omega, double fastest_speed, double trajectories, double seconds, double tol) {
    const double rate = std::max(omega, std::fabs(fastest_speed));  // rad/s swept at most
    const double periods = std::max(1.0, seconds * rate / (2 * std::numbers::pi));
    return trajectories * periods * 4 * std::pow(std::max(tol, 1e-16), -0.2);
}

namespace {

// The fastest a double pendulum of energy e can spin: all of |e| as the kinetic energy of the
// lighter bob on the shorter arm.
double speed_of_energy(const sim::model& m, double e) {
    return std::sqrt(2 * std::fabs(e) / (std::min(m.m1, m.m2) * std::pow(std::min(m.l1, m.l2), 2)));
}

}  // namespace

double estimated_steps(const scene& sc, const panel_spec& p) {
    const sim::model& m = sc.model;
    const double l = m.is_double() ? m.l1 : m.l;
    const double omega = std::sqrt(m.g / l);
    switch (p.kind) {
    case panel_kind::phase_portrait: {
        if (!p.trajectories) return 0;
        double fastest = 0;
        for (const auto& s : p.starts) fastest = std::max(fastest, std::fabs(s[1]));
        return trajectory_steps(omega, fastest, double(p.starts.size()), p.duration, 1e-10);
    }
    case panel_kind::flip_map: return trajectory_steps(omega, 0, double(p.size) * p.size, p.t_max, p.tol);
    case panel_kind::poincare: return trajectory_steps(omega, speed_of_energy(m, p.energy), p.count, p.duration, p.tol);
    // The variational method integrates 20 equations instead of 4.
    case panel_kind::lyapunov_energy: {
        const double e = p.energies.size() == 2 ? std::max(std::fabs(p.energies[0]), std::fabs(p.energies[1])) : 0;
        return 5 * trajectory_steps(omega, speed_of_energy(m, e), p.count, p.duration, p.tol);
    }
    case panel_kind::lyapunov_convergence: return 6 * trajectory_steps(omega, 0, 1, p.duration, p.tol);
    case panel_kind::pendulum_motion:
    case panel_kind::phase_point:
    case panel_kind::double_motion: {
        const double seconds = double(sc.video.frames) * sc.video.fps_den / sc.video.fps_num;
        const double motions = double(p.motions.size()) + p.cloud_count + p.fan_count;
        double fastest = std::max(std::fabs(p.cloud[2]), std::fabs(p.cloud[3]));
        for (const auto& s : p.motions) fastest = std::max({fastest, std::fabs(s[1]), std::fabs(s[3])});
        return trajectory_steps(omega, fastest, motions, seconds, 1e-10);
    }
    default: return 0;
    }
}

void check_shard_count(long long of, const std::string& where) {
    if (of < 1 || of > max_shards) throw usage_error(fmt::format("{}: of = {}: a shard count from 1 to {}", where, of, max_shards));
}

void check_steps(double steps, double max_steps, const std::string& what, const std::string& raise) {
    if (!(steps <= max_steps))
        throw usage_error(fmt::format("{}: needs about {:.2g} integration steps; at most {:.2g} (fewer or shorter trajectories, "
                                      "a looser tolerance{})",
                                      what, steps, max_steps, raise.empty() ? "" : ", or raise " + raise));
}

void check_scene_limits(const scene& sc, const limits& lim) {
    const double px_w = sc.width_pt * sc.dpi / 72, px_h = sc.height_pt * sc.dpi / 72;
    if (!(px_w < 32767.5 && px_h < 32767.5))
        throw usage_error(fmt::format("{}: scene: the PNG would be {:.0f} x {:.0f} pixels; each side at most 32767 (lower dpi or size)",
                                      sc.file, px_w, px_h));
    double total = 0, curves = 0, points = 0, cells = 0;
    for (std::size_t i = 0; i < sc.panels.size(); ++i) {
        const panel_spec& p = sc.panels[i];
        const std::string where = fmt::format("{}: [[panel]] {}", p.loc.str(), i + 1);
        const double steps = estimated_steps(sc, p);
        check_steps(steps, lim.max_steps, where, "--max-steps");
        total += steps;
        if (!(total <= lim.max_steps))
            throw usage_error(fmt::format("{}: with the panels before it, the scene needs about {:.2g} integration steps; at most {:.2g} "
                                          "(fewer or smaller panels, or raise --max-steps)",
                                          where, total, lim.max_steps));
        if (p.kind == panel_kind::phase_portrait)
            curves += double(p.trajectories ? p.starts.size() : p.levels.empty() ? std::size_t(p.level_count) : p.levels.size());
        if (!(curves <= max_curves))
            throw usage_error(fmt::format("{}: the scene's phase portraits would draw {:.0f} curves (levels and trajectories); at most {:.0f}",
                                          where, curves, max_curves));
        points += double(p.motions.size()) + p.cloud_count + p.fan_count;
        if (!(points <= max_moving_points))
            throw usage_error(fmt::format("{}: the animation would move {:.0f} points (starts, clouds, fans); at most {:.0f}",
                                          where, points, max_moving_points));
        if (p.kind == panel_kind::flip_map) cells += double(p.size) * p.size;
        if (!(cells <= max_grid_cells))
            throw usage_error(fmt::format("{}: the scene's flip maps would have {:.3g} cells; at most {:.3g}", where, cells, max_grid_cells));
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
