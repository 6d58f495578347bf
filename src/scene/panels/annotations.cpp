#include "scene/panels/annotations.hpp"

#include "scene/panels/common.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene::panels {

namespace {

const std::vector<std::pair<std::string, std::array<double, 2>>>& anchors() {
    static const std::vector<std::pair<std::string, std::array<double, 2>>> a{
        {"top-left", {0, 0}},   {"top", {0.5, 0}},      {"top-right", {1, 0}},    {"left", {0, 0.5}},     {"center", {0.5, 0.5}},
        {"right", {1, 0.5}},    {"bottom-left", {0, 1}}, {"bottom", {0.5, 1}},    {"bottom-right", {1, 1}},
    };
    return a;
}

std::string anchor_names() {
    std::vector<std::string> n;
    for (const auto& [name, v] : anchors()) n.push_back(name);
    return fmt::format("{}", fmt::join(n, ", "));
}

// The keys each shape takes besides `kind`; any other key present is refused, so that every
// accepted key does something.
const std::vector<std::string>& keys_of(annotation::shape s) {
    static const std::vector<std::string> text{"text", "at", "anchor", "color"};
    static const std::vector<std::string> arrow{"from", "to", "text", "anchor", "color", "dash", "width"};
    static const std::vector<std::string> line{"x", "y", "text", "label", "color", "dash", "width"};
    static const std::vector<std::string> band{"x", "y", "text", "color"};
    switch (s) {
    case annotation::shape::text: return text;
    case annotation::shape::arrow: return arrow;
    case annotation::shape::line: return line;
    default: return band;
    }
}

// A data point [x, y] in the units of the panel's axes.
render::point read_point(const table_reader& t, std::string_view key, const panel_spec& p) {
    const auto* n = t.node(key);
    const auto* a = n ? n->as_array() : nullptr;
    if (!a || a->size() != 2) t.fail(key, "expected [x, y] in the units of the panel's axes");
    const render::point q{axis_value(t, *a->get(0), key, p.x), axis_value(t, *a->get(1), key, p.y)};
    if (p.x.scale == render::axis_scale::log && !(q.x > 0)) t.fail_at(*a->get(0), key, "the x axis is logarithmic: x must be > 0");
    if (p.y.scale == render::axis_scale::log && !(q.y > 0)) t.fail_at(*a->get(1), key, "the y axis is logarithmic: y must be > 0");
    return q;
}

annotation read_one(const table_reader& t, const panel_spec& p) {
    annotation a;
    a.loc = t.where("kind");
    const std::string kind = t.choice("kind", "", {"text", "arrow", "line", "band"});
    if (kind.empty()) t.fail("kind", "missing; allowed: text, arrow, line, band");
    a.kind = kind == "text" ? annotation::shape::text : kind == "arrow" ? annotation::shape::arrow
           : kind == "line" ? annotation::shape::line : annotation::shape::band;
    const auto& own = keys_of(a.kind);
    for (const auto& k : key_names(annotation_key().keys))
        if (k != "kind" && t.has(k) && std::find(own.begin(), own.end(), k) == own.end())
            t.fail(k, fmt::format("not a key of a {} annotation; its keys: kind, {}", kind, fmt::join(own, ", ")));
    a.text = t.text("text", "");
    check_markup_at(t, "text", a.text);
    if (t.has("anchor")) {
        const std::string an = t.string("anchor", "center");
        for (const auto& [name, v] : anchors())
            if (an == name) a.anchor = v;
        if (!a.anchor) t.fail("anchor", fmt::format("'{}' is not an anchor; allowed: {}", an, anchor_names()));
    }
    a.style = read_curve_style(t);
    switch (a.kind) {
    case annotation::shape::text:
        if (a.text.empty()) t.fail("text", "a text annotation needs text = \"...\"");
        if (!t.has("at")) t.fail("at", "a text annotation needs at = [x, y]");
        a.at = read_point(t, "at", p);
        if (!a.anchor) a.anchor = std::array<double, 2>{0.5, 0.5};
        break;
    case annotation::shape::arrow:
        if (!t.has("from") || !t.has("to")) t.fail(t.has("from") ? "to" : "from", "an arrow needs from = [x, y] and to = [x, y]");
        a.from = read_point(t, "from", p);
        a.to = read_point(t, "to", p);
        if (a.from.x == a.to.x && a.from.y == a.to.y) t.fail("to", "the arrow's from and to are the same point");
        break;
    case annotation::shape::line:
    case annotation::shape::band: {
        const bool band = a.kind == annotation::shape::band;
        if (t.has("x") == t.has("y"))
            t.fail(t.has("x") ? "y" : "x", band ? "a band needs either x = [a, b] or y = [a, b]" : "a line needs either x = ... or y = ...");
        a.vertical = t.has("x");
        const std::string key = a.vertical ? "x" : "y";
        const axis_spec& ax = a.vertical ? p.x : p.y;
        if (band) {
            const auto v = axis_values(t, key, ax);
            if (v.size() != 2) t.fail(key, fmt::format("expected [a, b] with a < b, in the {} axis's units", key));
            if (!(v[0] < v[1])) t.fail(key, fmt::format("expected [a, b] with a < b; got a = {:g}, b = {:g}", v[0], v[1]));
            a.lo = v[0];
            a.hi = v[1];
        } else {
            const auto* n = t.node(key);
            if (n->is_array()) t.fail(key, fmt::format("a line is at one value ({} = ...); a band takes [a, b]", key));
            a.lo = a.hi = axis_value(t, *n, key, ax);
        }
        if (ax.scale == render::axis_scale::log && !(a.lo > 0)) t.fail(key, fmt::format("the {} axis is logarithmic: values must be > 0", key));
        break;
    }
    }
    return a;
}

bool inside(const render::axis& ax, double v) { return v >= std::min(ax.min, ax.max) && v <= std::max(ax.min, ax.max); }

// Against the axes as drawn: a kind that fits its axes to its data (data, time-series,
// spectrum) knows their range only once it is built.
void warn_outside(const render::panel& out, const annotation& a, const char* what, render::point q, render::figure& fig) {
    if (inside(out.x, q.x) && inside(out.y, q.y)) return;
    fig.warnings.push_back(fmt::format("{}: annotation: {} ({:g}, {:g}) lies outside the axes [{:g}, {:g}] x [{:g}, {:g}]; it is clipped",
                                       a.loc.str(), what, q.x, q.y, out.x.min, out.x.max, out.y.min, out.y.max));
}

}  // namespace

key_decl annotation_key() {
    key_decl k{"annotation", "array of tables", "", "none", "[[panel.annotation]] tables", "text, arrows, reference lines and bands on the plot"};
    k.keys = {
        {"kind", "string", "", "required", "text, arrow, line, band", "what the annotation is"},
        {"text", "text", "", "\"\"", "Pango markup; required for kind = \"text\"",
         "the text; an arrow's text at its tail; a line's or band's label inside the plot"},
        {"at", "[x, y]", "the axes' units", "required for text", "", "where the text is"},
        {"anchor", "string", "", "\"center\" (text); away from the arrow (arrow)", anchor_names(),
         "the point of the text's box placed at `at` (or at the arrow's tail)"},
        {"from", "[x, y]", "the axes' units", "required for arrow", "", "the arrow's tail"},
        {"to", "[x, y]", "the axes' units", "required for arrow", "not from", "the arrow's head"},
        {"x", "number, or [a, b] for a band", "the x axis's units", "", "line, band: x or y, not both; a < b",
         "a vertical line at x, or a band between x = a and x = b"},
        {"y", "number, or [a, b] for a band", "the y axis's units", "", "line, band: x or y, not both; a < b",
         "a horizontal line at y, or a band between y = a and y = b"},
    };
    for (auto& c : curve_style_keys()) {
        if (c.name == "label") c.meaning = "a line's entry in the legend (line only)";
        if (c.name == "color") c.meaning = "the colour of the text, arrow or line; a band's fill (give alpha: #rrggbbaa; default #80808033)";
        if (c.name == "dash" || c.name == "width") c.allowed += " (arrow, line)";
        k.keys.push_back(std::move(c));
    }
    return k;
}

std::vector<annotation> read_annotations(const table_reader& panel, const panel_spec& p) {
    std::vector<annotation> out;
    const auto* n = panel.node("annotation");
    if (!n) return out;
    const auto* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) panel.fail("annotation", "expected [[panel.annotation]] tables");
    if (arr->size() > 200) panel.fail("annotation", fmt::format("{} annotations; at most 200", arr->size()));
    static const auto keys = key_names(annotation_key().keys);
    for (const auto& e : *arr) {
        const table_reader t = panel.element("annotation", *e.as_table(), out.size() + 1, keys);
        out.push_back(read_one(t, p));
    }
    return out;
}

void add_annotations(const panel_spec& p, render::panel& out, render::figure& fig) {
    // Bands go under the curves (after a heat map, which would hide them), the rest over the
    // still layers: in an animation they stay with the cached background, under what moves.
    // They go before the first moving layer, so that the legend lists them in the same order
    // in every frame.
    std::size_t under = 0;
    while (under < out.layers.size() && !out.layers[under].moving && std::holds_alternative<render::heatmap_layer>(out.layers[under].content)) ++under;
    std::size_t over = under;
    while (over < out.layers.size() && !out.layers[over].moving) ++over;
    const auto put = [&](std::size_t& at, render::layer l) {
        out.layers.insert(out.layers.begin() + long(at), std::move(l));
        if (&at == &under) ++over;
        ++at;
    };
    for (const auto& a : p.annotations) {
        render::stroke s = stroke_of(a.style, 0);
        if (!s.dash_pt) s.dash_pt = std::vector<double>{};  // solid unless a dash is asked for
        switch (a.kind) {
        case annotation::shape::text: {
            warn_outside(out, a, "at", a.at, fig);
            render::text_layer t;
            t.at = a.at;
            t.markup = a.text;
            t.anchor_x = (*a.anchor)[0];
            t.anchor_y = (*a.anchor)[1];
            t.c = a.style.color;
            put(over, std::move(t));
            break;
        }
        case annotation::shape::arrow: {
            warn_outside(out, a, "from", a.from, fig);
            warn_outside(out, a, "to", a.to, fig);
            put(over, render::arrow_layer{a.from, a.to, s, a.text, a.anchor});
            break;
        }
        case annotation::shape::line:
        case annotation::shape::band: {
            const render::axis& ax = a.vertical ? out.x : out.y;
            const double lo = std::min(ax.min, ax.max), hi = std::max(ax.min, ax.max);
            if (a.hi < lo || a.lo > hi)
                fig.warnings.push_back(fmt::format("{}: annotation: the {} at {} = {} lies outside the axis [{:g}, {:g}]; it is not drawn",
                                                   a.loc.str(), a.kind == annotation::shape::band ? "band" : "line", a.vertical ? "x" : "y",
                                                   a.lo == a.hi ? fmt::format("{:g}", a.lo) : fmt::format("[{:g}, {:g}]", a.lo, a.hi), lo, hi));
            render::span_layer l;
            l.vertical = a.vertical;
            l.lo = a.lo;
            l.hi = a.hi;
            l.s = s;
            if (a.kind == annotation::shape::band) l.fill = a.style.color.value_or(render::color{0.5, 0.5, 0.5, 0.2});
            l.markup = a.text;
            l.legend = a.style.label;
            put(a.kind == annotation::shape::band ? under : over, std::move(l));
            break;
        }
        }
    }
}

}  // namespace kyvadlo::scene::panels
