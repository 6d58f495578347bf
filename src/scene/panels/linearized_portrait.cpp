#include "scene/panels/linearized_portrait.hpp"

#include "scene/build_figure.hpp"
#include "scene/panels/common.hpp"

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angular_velocity, p.y);
    p.arrows = int(r.integer("arrows", 1, 0, 20));
    if (m.kind != sim::model_kind::simple && m.kind != sim::model_kind::damped)
        r.fail("kind", "the linearised portrait is drawn for the simple or damped model");
}

void build(const scene& sc, const panel_spec& p, render::panel& out, render::figure&) { detail::build_linearized_portrait(sc, p, out); }
}  // namespace

const panel_unit& linearized_portrait_unit() {
    static const panel_unit u{panel_kind::linearized_portrait, false,
        {"linearized-portrait",
         "The simple or damped model linearised about each equilibrium φ = kπ, each in its own band of the φ axis (Figures 4.5, 4.6).",
         {x_phase_key(), y_phase_key(), {"arrows", "integer", "", "1", "0 to 20", "arrows a curve"}},
         "[[panel]]\nkind = \"linearized-portrait\"\nx = { range = [\"-3pi\", \"3pi\"], ticks = \"pi\" }\ny = { range = [-8, 8] }\n",
         "../tests/references/fig-4-5.png"},
        parse, build, nullptr, x_axis_pixels_per_radian};
    return u;
}

}  // namespace kyvadlo::scene::panels
