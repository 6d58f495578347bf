#include "scene/panels/panel_unit.hpp"

#include "scene/panels/common.hpp"
#include "sim/models.hpp"

#include <cmath>

namespace kyvadlo::scene::panels {

namespace {
struct energy_surface_options : panel_options {
    double azimuth = 0, elevation = 0, z_min = 0, z_max = 1;  // the view (deg) and the H range
    std::string z_label, plane_label;
};

// The view's angles are plain numbers in degrees, as the 3-D view takes them.
const key_decl azimuth_key = with_unit(number_key("azimuth", "number", quantity::plain, -37.5, -360, 360, "the view's direction"), "degrees");
const key_decl elevation_key = with_unit(number_key("elevation", "number", quantity::plain, 30, 0, 90, "the view's height"), "degrees");

void parse(const table_reader& r, panel_spec& p, energy_surface_options& own, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angular_velocity, p.y);
    const auto z = r.quantities("z", quantity::plain);
    if (!z.empty() && (z.size() != 2 || !(z[1] > z[0]) || !(std::fabs(z[0]) <= 1e12 && std::fabs(z[1]) <= 1e12)))
        r.fail("z", "expected [min, max] with min < max, each within ±1e12");
    own.z_min = z.empty() ? -m.omega() * m.omega() : z[0];
    own.z_max = z.empty() ? 3 * m.omega() * m.omega() : z[1];
    own.z_label = r.text("z_label", "<i>H</i>(<i>φ</i>, <i>v</i>)");
    own.plane_label = r.text("plane_label", "<i>h</i> = <i>ω</i><sup>2</sup>");
    check_markup_at(r, "z_label", own.z_label);
    check_markup_at(r, "plane_label", own.plane_label);
    own.azimuth = r.quantity(azimuth_key);
    own.elevation = r.quantity(elevation_key);
    if (m.kind != sim::model_kind::simple) r.fail("kind", "the energy surface is drawn for the simple model");
}

// H(phi, v) on a 61 x 41 grid, meshed every third line, and the plane h = w^2.
void build(const scene& sc, const panel_spec& p, const energy_surface_options& own, render::panel& out, render::figure&) {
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
    s.z_min = own.z_min;
    s.z_max = own.z_max;
    s.plane_z = sc.model.g / sc.model.l;  // h = w^2, the separatrix's level
    s.plane_label = own.plane_label;
    s.azimuth_deg = own.azimuth;
    s.elevation_deg = own.elevation;
    s.x_label = p.x.label;
    s.y_label = p.y.label;
    s.z_label = own.z_label;
    s.x_ticks = p.x.ticks;
    s.y_ticks = p.y.ticks;
    s.mesh_every = 3;
    out.layers.emplace_back(std::move(s));
}
}  // namespace

const panel_unit& energy_surface_unit() {
    static const panel_unit u = make_unit(kind<energy_surface_options>{
        .decl = {"energy-surface", "The simple pendulum's energy H(φ, v) as a surface in 3-D, cut by the plane h = ω² (Figure 4.2).",
         {x_phase_key(), y_phase_key(),
          {"z", "[min, max] of numbers", "1/s²", "[-ω², 3ω²]", "min < max, each within ±1e12", "the height range"},
          {"z_label", "text", "", "H(φ, v)", "Pango markup", "the height axis's label"},
          {"plane_label", "text", "", "h = ω²", "Pango markup", "the plane's label"},
          azimuth_key, elevation_key},
         "[[panel]]\nkind = \"energy-surface\"\nx = { range = [\"-pi\", \"pi\"], ticks = \"pi\" }\ny = { range = [-7, 7] }\n"
         "z = [-10, 30]\nz_label = \"<i>H</i>\"\nplane_label = \"<i>h</i>\"\nazimuth = -37.5\nelevation = 30\n",
         "img/fig-4-2.png"},
        .parse = parse, .build = build});
    return u;
}

}  // namespace kyvadlo::scene::panels
