// Diagrams without 2-D axes: the rigs (Figures 2.1, 5.1), the energy surface (Figure 4.2)
// and the double pendulum's normal modes.
#include "scene/build_figure.hpp"
#include "sim/models.hpp"
#include "sim/normal_modes.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace kyvadlo::scene::detail {

void build_rig(const scene& sc, const panel_spec& p, render::panel& out) {
    out.axes_shown = false;
    render::rig_layer r;
    r.which = p.kind == panel_kind::rig_double ? render::rig_layer::kind::double_pendulum : render::rig_layer::kind::simple;
    r.l1 = sc.model.is_double() ? sc.model.l1 : sc.model.l;
    r.l2 = sc.model.l2;
    r.phi = p.phi;
    r.gamma = p.gamma;
    r.forces = p.forces;
    out.layers.emplace_back(std::move(r));
}

void build_energy_surface(const scene& sc, const panel_spec& p, render::panel& out) {
    out.axes_shown = false;
    render::surface_layer s;
    s.grid.nx = 61;
    s.grid.ny = 41;
    s.grid.x0 = p.x.min;
    s.grid.x1 = p.x.max;
    s.grid.y0 = p.y.min;
    s.grid.y1 = p.y.max;
    for (int j = 0; j < s.grid.ny; ++j)
        for (int i = 0; i < s.grid.nx; ++i) {
            const double phi = s.grid.x0 + (s.grid.x1 - s.grid.x0) * i / (s.grid.nx - 1);
            const double v = s.grid.y0 + (s.grid.y1 - s.grid.y0) * j / (s.grid.ny - 1);
            s.grid.values.push_back(sim::energy(sc.model, {phi, v, 0, 0}));
        }
    s.z_min = p.z_min;
    s.z_max = p.z_max;
    s.plane_z = sc.model.g / sc.model.l;  // h = w^2, the separatrix's level
    s.plane_label = p.plane_label;
    s.azimuth_deg = p.azimuth;
    s.elevation_deg = p.elevation;
    s.x_label = p.x.label;
    s.y_label = p.y.label;
    s.z_label = p.z_label;
    s.x_ticks = p.x.ticks;
    s.y_ticks = p.y.ticks;
    s.mesh_every = 3;
    out.layers.emplace_back(std::move(s));
}

void build_mode_shape(const scene& sc, const panel_spec& p, render::panel& out) {
    out.axes_shown = false;
    const auto md = sim::normal_modes(sc.model);
    const bool in_phase = p.mode == "in-phase";
    const sim::normal_mode& mode = in_phase ? md.in_phase : md.anti_phase;
    render::rig_layer r;
    r.which = render::rig_layer::kind::double_pendulum;
    r.l1 = sc.model.l1;
    r.l2 = sc.model.l2;
    r.phi = p.phi;
    r.gamma = p.phi * mode.shape;
    r.axes = false;
    out.layers.emplace_back(std::move(r));
    const double pook = in_phase ? md.t1_pook : md.t2_pook;
    auto num = [](double v) { return fmt::format("{}{:.4f}", v < 0 ? "\u2212" : "", std::fabs(v)); };
    out.title = fmt::format("{}\n{} = {} s   ({}<sub>{}</sub> = {} s)\n<i>γ</i>/<i>φ</i> = {}", p.title,
                            p.period_label, num(mode.period), "<i>T</i>", in_phase ? "1" : "2", num(pook),
                            num(mode.shape));
}

}  // namespace kyvadlo::scene::detail
