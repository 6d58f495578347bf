// The double pendulum's flip-time map: the flip-map panel's build and the figure of `kyvadlo flipmap`.
#include "scene/build_figure.hpp"
#include "render/ticks.hpp"
#include "sim/flip_map.hpp"
#include "sim/lyapunov.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

constexpr double pi = std::numbers::pi;

// The colour bar spans 0 to log10(t_max): every flip time the map can hold, whatever the
// starts happen to reach.
render::heatmap_layer flip_heatmap(const sim::flip_map& fm, const sim::model& m, double t_max, const std::string& lang) {
    render::heatmap_layer h;
    h.grid.nx = h.grid.ny = fm.size;
    h.grid.x0 = h.grid.y0 = sim::flip_map_angle(fm.size, 0);
    h.grid.x1 = h.grid.y1 = sim::flip_map_angle(fm.size, fm.size - 1);
    const double unit = std::sqrt(m.l1 / m.g);
    for (double t : fm.t_flip)
        h.grid.values.push_back(t > 0 ? std::log10(t / unit) : std::numeric_limits<double>::quiet_NaN());
    h.v_min = 0;
    h.v_max = std::max(1.0, std::log10(t_max / unit));
    h.bar_label = lang == "cs" ? "log<sub>10</sub>(<i>t</i><sub>flip</sub> / √(<i>l</i><sub>1</sub>/<i>g</i>))"
                               : "log<sub>10</sub>(<i>t</i><sub>flip</sub> / √(<i>l</i><sub>1</sub>/<i>g</i>))";
    return h;
}

}  // namespace

render::figure flip_map_figure(const sim::flip_map& fm, const sim::model& m, double t_max, const std::string& lang,
                               double width_pt, double height_pt) {
    render::figure fig;
    fig.width_pt = width_pt;
    fig.height_pt = height_pt;
    render::panel p;
    p.x = {-pi, pi, render::axis_scale::linear, render::tick_kind::pi, "<i>φ</i><sub>0</sub>"};
    p.y = {-pi, pi, render::axis_scale::linear, render::tick_kind::pi, "<i>γ</i><sub>0</sub>"};
    p.equal_aspect = true;
    p.title = fmt::format("{} {}×{}, <i>t</i> ≤ {} s", lang == "cs" ? "čas do převrácení," : "flip time,", fm.size, fm.size,
                          render::figure_number(fmt::format("{:.3g}", t_max), lang == "cs" ? ',' : '.'));
    p.layers.emplace_back(flip_heatmap(fm, m, t_max, lang));
    fig.panels.push_back(std::move(p));
    return fig;
}

namespace detail {

void build_flip_map(const scene& sc, const panel_spec& p, render::panel& out, render::figure& fig) {
    const sim::model& m = sc.model;
    const double t_max = p.t_max;
    sim::flip_map fm;
    if (p.flip_times) {  // joined from shards
        fm.size = p.size;
        fm.t_flip = *p.flip_times;
    } else {
        fm = sim::compute_flip_map(m, p.size, t_max, p.tol, 0);
    }
    out.equal_aspect = true;
    out.layers.emplace_back(flip_heatmap(fm, m, t_max, sc.lang));
    // Chaotic starts lose their individual flip times past the predictability horizon.
    sim::lyapunov_options lo;
    lo.t_end = std::min(100.0, t_max);
    lo.tol = p.tol;
    const double lambda = sim::largest_lyapunov(m, {2 * pi / 3, 0, 2 * pi / 3, 0}, lo).lambda_max;
    const double horizon = sim::predictability_horizon(lambda, p.tol, 0.1);
    fig.notes.push_back(fmt::format(
        "{}: flip times past the predictability horizon {:.3g} s (lambda = {:.3g} 1/s at phi0 = gamma0 = 120 deg, tolerance "
        "{:g}, display limit 0.1 rad) are not individually trustworthy; {} shows times up to {:g} s",
        sc.name, horizon, lambda, p.tol, horizon < t_max ? "the map" : "the map stays within it:", t_max));
}

}  // namespace detail

}  // namespace kyvadlo::scene
