#include "scene/panels/panel_unit.hpp"

#include "scene/build_figure.hpp"
#include "scene/panels/approximation_curves.hpp"
#include "scene/panels/common.hpp"
#include "sim/period.hpp"

#include <algorithm>

namespace kyvadlo::scene::panels {

namespace {
struct period_trace_options : motion_options {
    std::array<double, 2> sweep{0, 0};         // amplitudes swept over the video, rad
    std::vector<std::string> approximations;   // names from sim::period_approximations()
};

void parse(const table_reader& r, panel_spec& p, period_trace_options& own, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::plain, p.y);
    own.sweep = read_sweep(r);
    own.approximations = read_approximations(r);
    if (m.kind != sim::model_kind::simple) r.fail("kind", "the period trace needs the simple model");
}

// T/T0 and the approximations up to the current amplitude, with a marker on each.
void draw_frame(const frame_view& f, const panel_plan& pp, const period_trace_options& own, render::panel& out) {
    const panel_spec& p = *pp.spec;
    const render::style& st = f.sc.style;
    out.x = detail::drawn_axis(p.x);
    if (p.x.rule.values.empty() && p.x.rule.step == 0) out.x.ticks = render::tick_kind::degrees;
    out.y = detail::drawn_axis(p.y);
    const double n = double(std::max<std::size_t>(1, f.times.size() - 1));
    const double a_now = own.sweep[0] + (own.sweep[1] - own.sweep[0]) * double(f.k) / n;
    auto trace = [&](auto ratio, const render::stroke& s, const std::string& legend) {
        render::line_layer l;
        l.s = s;
        l.legend = legend;
        render::polyline pl;
        for (int i = 0; i <= 400; ++i) {
            const double a = own.sweep[0] + (a_now - own.sweep[0]) * i / 400.0;
            pl.push_back({a, ratio(a)});
        }
        l.lines.push_back(std::move(pl));
        out.layers.emplace_back(std::move(l));
        render::line_layer dot;
        dot.line = false;
        dot.marker = render::marker_kind::circle;
        dot.marker_size_pt = 4 * st.line_width_pt;
        dot.s = s;
        dot.lines.push_back({{a_now, ratio(a_now)}});
        out.layers.emplace_back(std::move(dot));
    };
    trace([](double a) { return sim::period_ratio_exact(a); }, solid(0), "<i>T</i>/<i>T</i><sub>0</sub>");
    // Each approximation with the look it has in the period figures.
    for (const auto& name : own.approximations)
        trace(find_approximation(name).ratio, look_of(name, st).s, approximation_legend(name, f.sc.lang));
    mark_moving(out, 0);  // the traces grow with the amplitude
}

}  // namespace

const panel_unit& period_trace_unit() {
    static const panel_unit u = make_unit(kind<period_trace_options>{
        .animated = true,
        .axes = true,
        .decl = {"period-trace", "Animation: T/T0 and its approximations traced as the amplitude sweeps, with the pendulum at the current amplitude.",
         {axis_key("x", "amplitude", "rad", "range [-3.5, 3.5], label φ: give an amplitude range such as [\"0deg\", \"180deg\"]"),
          axis_key("y", "period ratio", "", "range [-3ω, 3ω], label v: give the ratios' range"),
          approximations_key(),
          sweep_key("required", "0 < from < to < 180°", "the amplitudes swept over the video")},
         "[video]\nsize = [320, 240]\nduration = \"1s\"\n\n[[panel]]\nkind = \"period-trace\"\nsweep = [\"1deg\", \"170deg\"]\n"
         "approximations = [\"T0\", \"bernoulli\"]\nx = { range = [\"0deg\", \"180deg\"], ticks = \"degrees\" }\ny = { range = [0.9, 3] }\n"
         "legend = \"top-left\"\n",
         "../tests/references/07-period-error.frame-000210.png"},
        .parse = parse, .draw_frame = draw_frame});
    return u;
}

}  // namespace kyvadlo::scene::panels
