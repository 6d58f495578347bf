#include "scene/panels/curve_panel.hpp"

#include "scene/panel_warnings.hpp"
#include "scene/panels/curve_style.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

key_decl curve_key(std::vector<key_decl> own, std::string meaning) {
    for (auto& k : curve_style_keys()) own.push_back(std::move(k));
    return {"curve", "array of tables", "", "required", fmt::format("1 to {} [[panel.curve]] tables", max_panel_curves),
            std::move(meaning), std::move(own)};
}

std::vector<table_reader> curve_tables(const table_reader& r, const key_decl& decl, std::vector<file_loc>& locs) {
    const auto* n = r.node("curve");
    if (!n) r.fail("curve", "the panel needs at least one [[panel.curve]] table");
    const auto* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables() || arr->empty()) r.fail("curve", "expected [[panel.curve]] tables");
    if (arr->size() > std::size_t(max_panel_curves))
        r.fail("curve", fmt::format("{} curves; at most {}", arr->size(), max_panel_curves));
    std::vector<table_reader> out;
    for (const auto& e : *arr) {
        out.push_back(r.element("curve", *e.as_table(), out.size() + 1, key_names(decl.keys)));
        locs.push_back(location_of(r.file(), e));
    }
    return out;
}

void read_curve_look(const table_reader& t, curve_spec& c, int series) {
    const curve_style cs = read_curve_style(t);
    c.label = cs.label;
    c.name = t.context() + (cs.label.empty() ? "" : fmt::format(" (label \"{}\")", cs.label));
    c.stroke = stroke_of(cs, series);
}

void read_curve_marks(const table_reader& t, curve_spec& c) {
    const point_marks marks = read_point_marks(t);
    c.marker = marks.marker;
    c.marker_size_pt = marks.size_pt;
    c.line = marks.line;
}

render::line_layer layer_of(const curve_spec& c) {
    render::line_layer l;
    l.s = c.stroke;
    l.legend = c.label;
    l.marker = c.marker;
    l.marker_size_pt = c.marker_size_pt;
    l.line = c.line;
    return l;
}

bool axis_has_range(const table_reader& r, const char* key) {
    const auto* n = r.node(key);
    return n && n->is_table() && n->as_table()->contains("range");
}

namespace {
// [lo, hi] widened to whole steps: decades on a log axis; the scene's tick step where it gives
// one; on an axis of degree or π ticks, the
// smallest step of those ticks (1° to 90°; π/4 to 2^k π) with at most six across, so that the
// axis ends on a labelled tick; else 1, 2 or 5 x 10^k, about six across.
void round_out(double& lo, double& hi, bool log, const render::axis& a) {
    const render::tick_kind ticks = a.ticks;
    if (log) {
        lo = std::pow(10.0, std::floor(std::log10(lo) + 1e-9));
        hi = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
        if (hi <= lo) hi = lo * 10;
        return;
    }
    if (hi <= lo) {
        const double d = lo == 0 ? 1 : 0.1 * std::fabs(lo);
        lo -= d;
        hi += d;
    }
    const double raw = (hi - lo) / 6;
    double step = 0;
    if (a.rule.step > 0) {
        step = a.rule.step;  // the scene's own step: the axis ends on its ticks
    } else if (ticks == render::tick_kind::degrees) {
        step = std::numbers::pi / 2;
        for (double d : {1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 45.0, 60.0, 90.0})
            if (d * std::numbers::pi / 180 >= raw) {
                step = d * std::numbers::pi / 180;
                break;
            }
        // Beyond a quarter turn a step: whole quarter turns.
        if (step < raw) step = std::numbers::pi / 2 * std::ceil(raw / (std::numbers::pi / 2));
    } else if (ticks == render::tick_kind::pi) {
        step = std::numbers::pi / 4;
        while (step < raw) step *= 2;
    } else {
        const double p = std::pow(10.0, std::floor(std::log10(raw)));
        step = 10 * p;
        for (double m : {1.0, 2.0, 5.0})
            if (m * p >= raw) {
                step = m * p;
                break;
            }
    }
    // A range that already ends on a step keeps it (to a rounding error), not one more step.
    lo = step * std::floor(lo / step + 1e-9);
    hi = step * std::ceil(hi / step - 1e-9);
}
}  // namespace

void fit_ranges(bool fit_x, bool fit_y, render::panel& out) {
    const bool fit[2] = {fit_x, fit_y};
    render::axis* axes[2] = {&out.x, &out.y};
    for (int k = 0; k < 2; ++k) {
        if (!fit[k]) continue;
        const bool log = axes[k]->scale == render::axis_scale::log;
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& layer : out.layers)
            if (const auto* l = std::get_if<render::line_layer>(&layer.content))
                for (const auto& pl : l->lines)
                    for (const auto& pt : pl) {
                        const double v = k == 0 ? pt.x : pt.y;
                        if (!std::isfinite(v) || (log && !(v > 0))) continue;
                        lo = std::min(lo, v);
                        hi = std::max(hi, v);
                    }
        if (!(lo <= hi)) continue;  // nothing drawable: the axis keeps its default
        round_out(lo, hi, log, *axes[k]);
        axes[k]->min = lo;
        axes[k]->max = hi;
    }
}

void add_curve_layers(const curve_panel_options& own, std::vector<render::polyline> samples, render::panel& out, render::figure& fig) {
    const bool log_x = out.x.scale == render::axis_scale::log, log_y = out.y.scale == render::axis_scale::log;
    for (std::size_t i = 0; i < own.curves.size(); ++i) {
        render::line_layer l = layer_of(own.curves[i]);
        render::polyline pl = samples[i];
        // A log axis cannot show 0 or below: a gap there.
        for (auto& pt : pl)
            if ((log_x && !(pt.x > 0)) || (log_y && !(pt.y > 0))) pt.y = std::numeric_limits<double>::quiet_NaN();
        l.lines.push_back(std::move(pl));
        out.layers.emplace_back(std::move(l));
    }
    fit_ranges(own.x_auto, own.y_auto, out);
    for (std::size_t i = 0; i < own.curves.size(); ++i) warn_curve_loss(own.curves[i].loc, own.curves[i].name, samples[i], out, fig.warnings);
}

}  // namespace kyvadlo::scene::panels
