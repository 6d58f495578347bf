#include "scene/build_figure.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace detail {

render::panel frame_of(const panel_spec& p) {
    render::panel out;
    out.left = p.position[0];
    out.top = p.position[1];
    out.width = p.position[2];
    out.height = p.position[3];
    out.x = {p.x.min, p.x.max, p.x.scale, p.x.ticks, p.x.label};
    out.y = {p.y.min, p.y.max, p.y.scale, p.y.ticks, p.y.label};
    out.title = p.title;
    out.legend = p.legend;
    return out;
}

int samples_for(const scene& sc, const panel_spec& p) {
    return std::clamp(int(sc.width_pt * p.position[2] / 0.75), 100, 4000);
}

}  // namespace detail

render::figure build_figure(const scene& sc) {
    using namespace detail;
    render::figure fig;
    fig.width_pt = sc.width_pt;
    fig.height_pt = sc.height_pt;
    for (const auto& p : sc.panels) {
        render::panel out = frame_of(p);
        switch (p.kind) {
        case panel_kind::phase_portrait: build_phase_portrait(sc, p, out); break;
        case panel_kind::linearized_portrait: build_linearized_portrait(sc, p, out); break;
        case panel_kind::period_curves: build_period_curves(sc, p, out); break;
        case panel_kind::period_errors: build_period_errors(sc, p, out); break;
        case panel_kind::energy_surface: build_energy_surface(sc, p, out); break;
        case panel_kind::rig_simple:
        case panel_kind::rig_double: build_rig(sc, p, out); break;
        case panel_kind::mode_shape: build_mode_shape(sc, p, out); break;
        case panel_kind::flip_map: build_flip_map(sc, p, out, fig); break;
        case panel_kind::poincare: build_poincare(sc, p, out); break;
        case panel_kind::lyapunov_energy: build_lyapunov_energy(sc, p, out); break;
        case panel_kind::lyapunov_convergence: build_lyapunov_convergence(sc, p, out, fig); break;
        case panel_kind::pendulum_motion:
        case panel_kind::phase_point:
        case panel_kind::double_motion:
        case panel_kind::period_trace:
            throw usage_error(fmt::format("{}: an animation panel is drawn frame by frame (render the scene as a video)", p.loc.str()));
        }
        fig.panels.push_back(std::move(out));
    }
    return fig;
}

}  // namespace kyvadlo::scene
