#include "scene/limits.hpp"

#include "core/error.hpp"
#include "scene/panels/panel_unit.hpp"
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

double speed_of_energy(const sim::model& m, double e) {
    return std::sqrt(2 * std::fabs(e) / (std::min(m.m1, m.m2) * std::pow(std::min(m.l1, m.l2), 2)));
}

double integration_work(const scene& sc, double fastest_speed, double trajectories, double seconds, double tol) {
    const sim::model& m = sc.model;
    return trajectory_steps(std::sqrt(m.g / (m.is_double() ? m.l1 : m.l)), fastest_speed, trajectories, seconds, tol);
}

double estimated_steps(const scene& sc, const panel_spec& p) {
    const auto& u = *p.unit;
    return u.steps ? u.steps(sc, p) : 0;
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
        const panel_unit& u = *p.unit;
        if (u.curves) curves += u.curves(p);
        if (!(curves <= max_curves))
            throw usage_error(fmt::format("{}: the scene's panels would draw {:.0f} curves (levels and trajectories); at most {:.0f}",
                                          where, curves, max_curves));
        if (u.animated) {
            const auto& mo = p.options<motion_options>();
            points += double(mo.motions.size()) + mo.cloud_count + mo.fan_count;
        }
        if (!(points <= max_moving_points))
            throw usage_error(fmt::format("{}: the animation would move {:.0f} points (starts, clouds, fans); at most {:.0f}",
                                          where, points, max_moving_points));
        if (u.grid_cells) cells += u.grid_cells(p);
        if (!(cells <= max_grid_cells))
            throw usage_error(fmt::format("{}: the scene's grids of starts (flip maps) would have {:.3g} cells; at most {:.3g}", where, cells, max_grid_cells));
    }
}

// Pixels a radian of angle moves on the finest panel.
double pixels_per_radian(const scene& sc) {
    const double px_w = sc.width_pt * sc.dpi / 72, px_h = sc.height_pt * sc.dpi / 72;
    double best = 0;
    for (const auto& p : sc.panels) {
        const auto& u = *p.unit;
        if (u.pixels_per_radian) best = std::max(best, u.pixels_per_radian(p, px_w * p.position[2], px_h * p.position[3]));
    }
    return best;
}

}  // namespace kyvadlo::scene
