#include "scene/panels/panel_unit.hpp"

#include "scene/model_reader.hpp"
#include "scene/localized.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/computed_curves.hpp"
#include "scene/panels/curve_panel.hpp"
#include "sim/models.hpp"
#include "sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {

key_decl series_curve_key() { return curve_key(computed_curve_keys(), "the curves, each a quantity of one motion"); }

key_decl series_x_key() {
    return axis_key("x", "time", "s", "range [0, 10 s], label time t [s]; the range is the time computed");
}
key_decl series_y_key() {
    return axis_key("y", "quantity", "rad, rad/s, 1/s² or J", "range fitted to the curves, label of their quantity");
}

void parse(const table_reader& r, panel_spec& p, curve_panel_options& own, const sim::model& m) {
    std::vector<file_loc> locs;
    const auto tables = curve_tables(r, series_curve_key(), locs);
    for (std::size_t i = 0; i < tables.size(); ++i) {
        curve_spec c;
        c.loc = locs[i];
        parse_computed_curve(tables[i], c, m, p.warnings);
        read_curve_look(tables[i], c, int(i));
        own.curves.push_back(std::move(c));
    }
    const auto& q = own.curves.front().quantity;
    const bool same = std::all_of(own.curves.begin(), own.curves.end(), [&](const curve_spec& c) { return c.quantity == q; });
    p.x = read_axis(r, "x", quantity::time,
                    {0.0, 10.0, render::axis_scale::linear, render::tick_kind::automatic, localized{"čas <i>t</i>", "time <i>t</i>"}(r.lang()), "s"});
    if (!(p.x.min >= 0)) r.fail("x", "the time axis starts at 0 s or later (the motions start at t = 0)");
    if (p.x.max > 1e7) r.fail("x", "at most 1e7 s");
    own.y_auto = !axis_has_range(r, "y");
    // A fitted range replaces [1, 10], which a log axis allows too.
    const auto [name, unit] = same ? quantity_label(q, own.curves.front().model.is_double()) : std::pair<std::string, std::string>{};
    p.y = read_axis(r, "y", same ? axis_quantity(q) : quantity::plain,
                    {1.0, 10.0, q == "energy-error" ? render::axis_scale::log : render::axis_scale::linear, render::tick_kind::automatic,
                     name, unit});
}

void build(const scene& sc, const panel_spec& p, const curve_panel_options& own, render::panel& out, render::figure& fig) {
    std::vector<render::polyline> samples;
    for (const auto& c : own.curves) samples.push_back(compute_curve(sc, p, c, own.curves.size(), false, p.x.min, p.x.max).line);
    add_curve_layers(own, std::move(samples), out, fig);
}

double steps(const scene&, const panel_spec& p, const curve_panel_options& own) {
    double total = 0;
    for (const auto& c : own.curves) total += curve_steps(c, p.x.max);
    return total;
}

// The unit of a quantity's error.
std::string unit_of_quantity(const std::string& q, bool double_model) {
    if (q == "phi" || q == "gamma") return "rad";
    if (q == "dphi" || q == "dgamma") return "rad/s";
    if (q == "energy" || q == "energy-above-minimum") return double_model ? "J" : "1/s²";
    return "relative";
}

std::vector<curve_report> reports(const scene& sc, const panel_spec& p, const curve_panel_options& own) {
    std::vector<curve_report> out;
    for (const auto& c : own.curves) {
        const auto cc = compute_curve(sc, p, c, own.curves.size(), true, p.x.min, p.x.max);
        out.push_back({c.quantity, unit_of_quantity(c.quantity, c.model.is_double()), cc.tr.used, cc.tr.tol, cc.tr.step, cc.tr.t.size(), cc.error});
    }
    return out;
}

}  // namespace

const panel_unit& time_series_unit() {
    static const panel_unit u = make_unit(kind<curve_panel_options>{
        .axes = true,
        .decl = {"time-series", "Quantities of motions against time: φ, φ̇, γ, γ̇, the energy or its relative error, each curve its own start, "
                        "model and method.",
         {series_x_key(), series_y_key(), series_curve_key()},
         "[[panel]]\nkind = \"time-series\"\nx = { range = [\"0s\", \"6s\"] }\nlegend = \"top-right\"\n\n"
         "[[panel.curve]]\nquantity = \"phi\"\nstart = [\"120deg\", 0]\nlabel = \"simple\"\n\n"
         "[[panel.curve]]\nquantity = \"phi\"\nstart = [\"120deg\", 0]\nmodel = { kind = \"damped\", c = \"0.3/s\" }\nmethod = \"rk4\"\n"
         "step = \"5ms\"\ntol = 1e-9\nlabel = \"damped\"\ncolor = \"red\"\ndash = \"dashed\"\nwidth = 1\n",
         "../tests/references/phi-linear-vs-nonlinear.png"},
        .parse = parse, .build = build, .steps = steps, .curve_reports = reports});
    return u;
}

}  // namespace kyvadlo::scene::panels
