#include "scene/panels/curve_panel.hpp"

#include "scene/panels/curve_style.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
// [lo, hi] widened to whole steps of 1, 2 or 5 x 10^k, about six of them across.
void round_out(double& lo, double& hi, bool log) {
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
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10 * p;
    for (double m : {1.0, 2.0, 5.0})
        if (m * p >= raw) {
            step = m * p;
            break;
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
            if (const auto* l = std::get_if<render::line_layer>(&layer))
                for (const auto& pl : l->lines)
                    for (const auto& pt : pl) {
                        const double v = k == 0 ? pt.x : pt.y;
                        if (!std::isfinite(v) || (log && !(v > 0))) continue;
                        lo = std::min(lo, v);
                        hi = std::max(hi, v);
                    }
        if (!(lo <= hi)) continue;  // nothing drawable: the axis keeps its default
        round_out(lo, hi, log);
        axes[k]->min = lo;
        axes[k]->max = hi;
    }
}

}  // namespace kyvadlo::scene::panels
