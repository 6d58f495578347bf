#include "scene/panels/mode_shape.hpp"

#include "scene/build_figure.hpp"

#include "scene/panels/common.hpp"

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model& m) {
    p.mode = r.choice("mode", "in-phase", {"in-phase", "anti-phase"});
    p.phi = r.quantity("phi", quantity::angle, 0.35, 0.01, 1.2);
    p.period_label = r.text("period_label", "<i>T</i>");
    check_markup_at(r, "period_label", p.period_label);
    if (!m.is_double()) r.fail("kind", "mode shapes need the double model");
}
void build(const scene& sc, const panel_spec& p, render::panel& out, render::figure&) { detail::build_mode_shape(sc, p, out); }
}  // namespace

const panel_unit& mode_shape_unit() {
    static const panel_unit u{panel_kind::mode_shape, false,
        {"mode-shape", "A normal mode of the double pendulum drawn as the arms' shape, with its exact period beside T1, T2.",
         {{"mode", "string", "", "\"in-phase\"", "in-phase, anti-phase", "which mode"},
          {"phi", "angle", "rad", "0.35 rad", "0.01 to 1.2 rad", "the drawn amplitude of the upper arm"},
          {"period_label", "text", "", "T", "Pango markup", "written before the periods"}},
         "[model]\nkind = \"double\"\n\n[[panel]]\nkind = \"mode-shape\"\nposition = [0, 0, 0.5, 1]\nmode = \"in-phase\"\n"
         "phi = \"20deg\"\nperiod_label = \"<i>T</i>\"\n\n[[panel]]\nkind = \"mode-shape\"\nposition = [0.5, 0, 0.5, 1]\nmode = \"anti-phase\"\n",
         "../tests/references/fig-normal-modes.png"},
        parse, build};
    return u;
}

}  // namespace kyvadlo::scene::panels
