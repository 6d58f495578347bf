#include "scene/panels/period_curves.hpp"

#include "scene/panels/common.hpp"

#include <algorithm>

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, period_x());
    p.y = read_axis(r, "y", quantity::time, period_y());
    if (r.has("legend")) p.legend = read_legend(r);
    read_approximations(r, p);
    p.exact = r.boolean("exact", true);
    p.markers = r.boolean("markers", false);
    if (p.x.max >= 3.14159265358979) r.fail("x", "amplitudes must stay below 180 deg");
    if (p.x.min < 0) r.fail("x", "amplitudes must be >= 0");
    if (m.kind != sim::model_kind::simple) r.fail("kind", "period panels need the simple model");
}

// The exact T and T0 times each approximation's ratio, one series each.
void build(const scene& sc, const panel_spec& p, render::panel& out, render::figure&) {
    const double T0 = sim::period_small_angle(sc.model.l, sc.model.g);
    const auto amp = amplitudes(sc, p);
    int series = 0;
    if (p.exact) {
        render::line_layer l;
        l.s.series = series++;
        l.legend = "<i>T</i>";
        render::polyline pl;
        for (double a : amp) pl.push_back({a, sim::period_exact(a, sc.model.l, sc.model.g)});
        l.lines.push_back(std::move(pl));
        out.layers.emplace_back(std::move(l));
    }
    for (const auto& name : p.approximations) {
        const auto& ap = find_approximation(name);
        render::line_layer l;
        l.s.series = series++;
        l.legend = approximation_legend(name, sc.lang);
        render::polyline pl;
        for (double a : amp) pl.push_back({a, T0 * ap.ratio(a)});
        l.lines.push_back(std::move(pl));
        set_period_markers(l, p, std::max(0, l.s.series - 1), amp.size());
        out.layers.emplace_back(std::move(l));
    }
}
}  // namespace

const panel_unit& period_curves_unit() {
    static const panel_unit u{panel_kind::period_curves, false,
        {"period-curves", "The simple pendulum's period T against the amplitude φ0, exact and approximated (Figure 4.3).",
         {period_x_key(), axis_key("y", "period", "s", "range [0, 1], no label"), approximations_key(),
          {"exact", "boolean", "", "true", "", "draw the exact period"},
          legend_key(),
          markers_key()},
         "[[panel]]\nkind = \"period-curves\"\napproximations = [\"T0\", \"bernoulli\"]\nexact = true\nmarkers = true\n"
         "x = { range = [\"0deg\", \"170deg\"], ticks = \"degrees\" }\ny = { range = [\"1.8s\", \"5s\"], label = \"<i>T</i> (s)\" }\n"
         "legend = \"top-left\"\n",
         "../tests/references/fig-4-3.png"},
        parse, build};
    return u;
}

}  // namespace kyvadlo::scene::panels
