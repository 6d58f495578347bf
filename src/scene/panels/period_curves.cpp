#include "scene/panels/panel_unit.hpp"

#include "scene/panels/approximation_curves.hpp"
#include "scene/panels/common.hpp"

namespace kyvadlo::scene::panels {

namespace {
const key_decl exact_key = boolean_key("exact", true, "draw the exact period");

void parse(const table_reader& r, panel_spec& p, period_options& own, const sim::model& m) {
    read_period_panel(r, p, own, m, quantity::time);
    own.exact = r.boolean(exact_key);
}

// The exact T (the style's first series) and T0 times each approximation's ratio.
void build(const scene& sc, const panel_spec& p, const period_options& own, render::panel& out, render::figure&) {
    const double T0 = sim::period_small_angle(sc.model.l, sc.model.g);
    const auto amp = amplitudes(sc, p);
    if (own.exact) {
        render::line_layer l;
        l.s = solid(0);
        l.legend = "<i>T</i>";
        render::polyline pl;
        for (double a : amp) pl.push_back({a, sim::period_exact(a, sc.model.l, sc.model.g)});
        l.lines.push_back(std::move(pl));
        out.layers.emplace_back(std::move(l));
    }
    add_approximation_curves(sc, own, amp, [T0](double (*ratio)(double), double a) { return T0 * ratio(a); }, out);
}
}  // namespace

const panel_unit& period_curves_unit() {
    static const panel_unit u = make_unit(kind<period_options>{
        .axes = true,
        .decl = {"period-curves", "The simple pendulum's period T against the amplitude φ0, exact and approximated (Figure 4.3).",
         {period_x_key(), axis_key("y", "period", "s", "range [0, 1], no label"), approximations_key(),
          exact_key,
          markers_key()},
         "[[panel]]\nkind = \"period-curves\"\napproximations = [\"T0\", \"bernoulli\"]\nexact = true\nmarkers = true\n"
         "x = { range = [\"0deg\", \"170deg\"], ticks = \"degrees\" }\ny = { range = [\"1.8s\", \"5s\"], label = \"<i>T</i> (s)\" }\n"
         "legend = \"top-left\"\n",
         "../tests/references/fig-4-3.png"},
        .parse = parse, .build = build});
    return u;
}

}  // namespace kyvadlo::scene::panels
