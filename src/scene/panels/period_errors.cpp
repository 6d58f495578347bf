#include "scene/panels/panel_unit.hpp"

#include "scene/panels/approximation_curves.hpp"
#include "scene/panels/common.hpp"

#include <cmath>
#include <limits>

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, period_options& own, const sim::model& m) {
    read_period_panel(r, p, own, m, quantity::plain);
}

// Each approximation's relative error against the exact period; its magnitude on a log axis.
void build(const scene& sc, const panel_spec& p, const period_options& own, render::panel& out, render::figure&) {
    const bool log = p.y.scale == render::axis_scale::log;
    add_approximation_curves(sc, own, amplitudes(sc, p), [log](double (*ratio)(double), double a) {
        const double exact = sim::period_ratio_exact(a);
        const double e = (ratio(a) - exact) / exact;
        // On a log axis the magnitude; zero crossings become gaps, not -infinity.
        return log ? (std::fabs(e) > 0 ? std::fabs(e) : std::numeric_limits<double>::quiet_NaN()) : e;
    }, out);
}
}  // namespace

const panel_unit& period_errors_unit() {
    static const panel_unit u = make_unit(kind<period_options>{
        .axes = true,
        .decl = {"period-errors", "The relative errors |T_approx/T - 1| of period approximations against the amplitude (Figure 4.4).",
         {period_x_key(), axis_key("y", "relative error", "", "range [0, 1], no label; scale = \"log\" suits errors"),
          approximations_key(),
          markers_key()},
         "[[panel]]\nkind = \"period-errors\"\napproximations = [\"bernoulli\", \"lima-arun\", \"kidd-fogg\"]\n"
         "x = { range = [\"1deg\", \"150deg\"], ticks = \"degrees\" }\ny = { range = [1e-7, 1], scale = \"log\", label = \"relative error\" }\n"
         "legend = \"bottom-right\"\n",
         "../tests/references/fig-4-4.png"},
        .parse = parse, .build = build});
    return u;
}

}  // namespace kyvadlo::scene::panels
