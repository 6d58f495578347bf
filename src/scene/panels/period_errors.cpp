#include "scene/panels/period_errors.hpp"

#include "scene/panels/common.hpp"

#include <cmath>
#include <limits>

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, period_x());
    p.y = read_axis(r, "y", quantity::plain, period_y());
    if (r.has("legend")) p.legend = read_legend(r);
    read_approximations(r, p);
    p.exact = false;
    p.markers = r.boolean("markers", false);
    if (p.x.max >= 3.14159265358979) r.fail("x", "amplitudes must stay below 180 deg");
    if (p.x.min < 0) r.fail("x", "amplitudes must be >= 0");
    if (m.kind != sim::model_kind::simple) r.fail("kind", "period panels need the simple model");
}

// Each approximation's relative error against the exact period; its magnitude on a log axis.
void build(const scene& sc, const panel_spec& p, render::panel& out, render::figure&) {
    const auto amp = amplitudes(sc, p);
    const bool log = p.y.scale == render::axis_scale::log;
    int series = 1;  // series 0 is the exact T in the period figure: keep the same styles
    for (const auto& name : p.approximations) {
        const auto& ap = find_approximation(name);
        render::line_layer l;
        l.s.series = series++;
        l.legend = approximation_legend(name, sc.lang);
        render::polyline pl;
        for (double a : amp) {
            const double exact = sim::period_ratio_exact(a);
            const double e = (ap.ratio(a) - exact) / exact;
            // On a log axis the magnitude; zero crossings become gaps, not -infinity.
            pl.push_back({a, log ? (std::fabs(e) > 0 ? std::fabs(e) : std::numeric_limits<double>::quiet_NaN()) : e});
        }
        l.lines.push_back(std::move(pl));
        set_period_markers(l, p, std::max(0, l.s.series - 1), amp.size());
        out.layers.emplace_back(std::move(l));
    }
}
}  // namespace

const panel_unit& period_errors_unit() {
    static const panel_unit u{panel_kind::period_errors, false,
        {"period-errors", "The relative errors |T_approx/T - 1| of period approximations against the amplitude (Figure 4.4).",
         {period_x_key(), axis_key("y", "relative error", "", "range [0, 1], no label; scale = \"log\" suits errors"),
          approximations_key(),
          legend_key(),
          markers_key()},
         "[[panel]]\nkind = \"period-errors\"\napproximations = [\"bernoulli\", \"lima-arun\", \"kidd-fogg\"]\n"
         "x = { range = [\"1deg\", \"150deg\"], ticks = \"degrees\" }\ny = { range = [1e-7, 1], scale = \"log\", label = \"relative error\" }\n"
         "legend = \"bottom-right\"\n",
         "../tests/references/fig-4-4.png"},
        parse, build};
    return u;
}

}  // namespace kyvadlo::scene::panels
