#include "scene/panels/panel_unit.hpp"

#include "render/ticks.hpp"
#include "scene/panels/common.hpp"
#include "sim/normal_modes.hpp"

#include <cmath>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
struct mode_shape_options : panel_options {
    std::string mode;               // which normal mode
    double phi = 0;                 // the upper arm's amplitude, rad
    std::string period_label;       // markup before the periods
};

const key_decl mode_key = choice_key("mode", "in-phase", {"in-phase", "anti-phase"}, "which mode");
const key_decl phi_key = number_key("phi", "angle", quantity::angle, 0.35, 0.01, 1.2, "the drawn amplitude of the upper arm");

void parse(const table_reader& r, panel_spec&, mode_shape_options& own, const sim::model& m) {
    own.mode = r.choice(mode_key);
    own.phi = r.quantity(phi_key);
    own.period_label = r.text("period_label", "<i>T</i>");
    check_markup_at(r, "period_label", own.period_label);
    if (!m.is_double()) r.fail("kind", "mode shapes need the double model");
}

// The arms along the mode's exact shape, its period beside Pook's T1 or T2 and the ratio γ/φ.
void build(const scene& sc, const panel_spec& p, const mode_shape_options& own, render::panel& out, render::figure&) {
    out.axes_shown = false;
    const auto md = sim::normal_modes(sc.model);
    const bool in_phase = own.mode == "in-phase";
    const sim::normal_mode& mode = in_phase ? md.in_phase : md.anti_phase;
    render::rig_layer r;
    r.which = render::rig_layer::kind::double_pendulum;
    r.l1 = sc.model.l1;
    r.l2 = sc.model.l2;
    r.phi = own.phi;
    r.gamma = own.phi * mode.shape;
    r.axes = false;
    out.layers.emplace_back(std::move(r));
    const double pook = in_phase ? md.t1_pook : md.t2_pook;
    auto num = [&](double v) { return render::figure_number(fmt::format("{:.4f}", v), render::decimal_of(sc.style)); };
    out.title = fmt::format("{}\n{} = {} s   ({}<sub>{}</sub> = {} s)\n<i>γ</i>/<i>φ</i> = {}", p.title,
                            own.period_label, num(mode.period), "<i>T</i>", in_phase ? "1" : "2", num(pook),
                            num(mode.shape));
}
}  // namespace

const panel_unit& mode_shape_unit() {
    static const panel_unit u = make_unit(kind<mode_shape_options>{
        .decl = {"mode-shape", "A normal mode of the double pendulum drawn as the arms' shape, with its exact period beside T1, T2.",
         {mode_key, phi_key,
          {"period_label", "text", "", "T", "Pango markup", "written before the periods"}},
         "[model]\nkind = \"double\"\n\n[[panel]]\nkind = \"mode-shape\"\nposition = [0, 0, 0.5, 1]\nmode = \"in-phase\"\n"
         "phi = \"20deg\"\nperiod_label = \"<i>T</i>\"\n\n[[panel]]\nkind = \"mode-shape\"\nposition = [0.5, 0, 0.5, 1]\nmode = \"anti-phase\"\n",
         "../tests/references/fig-normal-modes.png"},
        .parse = parse, .build = build});
    return u;
}

}  // namespace kyvadlo::scene::panels
