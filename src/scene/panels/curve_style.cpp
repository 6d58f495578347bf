#include "scene/panels/curve_style.hpp"

#include "scene/panels/common.hpp"
#include "scene/toml_reader.hpp"

#include <utility>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
// A few names a user writes without looking up a hex code; everything else is #rrggbb[aa].
const std::vector<std::pair<std::string, render::color>>& named_colors() {
    static const std::vector<std::pair<std::string, render::color>> names{
        {"black", {0, 0, 0, 1}},          {"grey", {0.5, 0.5, 0.5, 1}},       {"red", {0.75, 0.1, 0.1, 1}},
        {"blue", {0.0, 0.27, 0.68, 1}},   {"green", {0.0, 0.5, 0.2, 1}},      {"orange", {0.9, 0.45, 0.0, 1}},
        {"purple", {0.45, 0.1, 0.55, 1}}, {"brown", {0.55, 0.3, 0.0, 1}},
    };
    return names;
}

// Named dash patterns in pt, matching the style's default dash cycle.
const std::vector<std::pair<std::string, std::vector<double>>>& named_dashes() {
    static const std::vector<std::pair<std::string, std::vector<double>>> names{
        {"solid", {}}, {"dashed", {5, 2.5}}, {"dotted", {1.2, 1.8}}, {"dash-dot", {6, 2, 1.2, 2}},
    };
    return names;
}

std::string names_of(const auto& list) {
    std::string s;
    for (const auto& [n, v] : list) s += (s.empty() ? "" : ", ") + n;
    return s;
}
}  // namespace

namespace {
key_decl width_key() { return number_key("width", "number", quantity::page_length, "the style's line width", 0.05, 20, "the curve's line width"); }
}  // namespace

std::vector<key_decl> curve_style_keys() {
    return {
        {"label", "text", "", "\"\"", "Pango markup", "the curve's entry in the legend; none without it"},
        {"color", "string", "", "the style's next palette colour", "#rrggbb, #rrggbbaa, " + names_of(named_colors()),
         "the curve's colour"},
        {"dash", "string or array of numbers", "pt", "the style's next dash pattern",
         names_of(named_dashes()) + ", or [on, off, ...] lengths > 0", "the curve's dash pattern"},
        width_key(),
    };
}

key_decl curve_table_key(std::string name, std::string meaning) {
    key_decl k{std::move(name), "table", "", "the style's look by index, the kind's label", "label, color, dash, width", std::move(meaning)};
    k.keys = curve_style_keys();
    return k;
}

curve_style read_curve_table(const table_reader& r, std::string_view name) {
    static const auto keys = key_names(curve_style_keys());
    if (auto t = r.table(name, keys)) return read_curve_style(*t);
    return {};
}

std::optional<render::color> read_color(const table_reader& r, std::string_view key) {
    const auto* n = r.node(key);
    if (!n) return std::nullopt;
    const auto* s = n->as_string();
    if (!s) r.fail(key, "expected a colour as a string: #rrggbb, #rrggbbaa or one of " + names_of(named_colors()));
    render::color c;
    bool found = render::parse_color(s->get(), c);
    for (const auto& [name, v] : named_colors())
        if (!found && s->get() == name) c = v, found = true;
    if (!found)
        r.fail(key, fmt::format("\"{}\" is not a colour; expected #rrggbb, #rrggbbaa or one of {}", s->get(), names_of(named_colors())));
    return c;
}

curve_style read_curve_style(const table_reader& r) {
    curve_style cs;
    cs.label = r.text("label", "");
    check_markup_at(r, "label", cs.label);
    cs.color = read_color(r, "color");
    if (const auto* n = r.node("dash")) {
        if (const auto* s = n->as_string()) {
            for (const auto& [name, v] : named_dashes())
                if (s->get() == name) cs.dash = v;
            if (!cs.dash)
                r.fail("dash", fmt::format("\"{}\" is not a dash pattern; expected one of {}, or an array of lengths in pt",
                                           s->get(), names_of(named_dashes())));
        } else if (const auto* a = n->as_array()) {
            if (a->size() % 2 != 0 || a->size() > 16)
                r.fail("dash", "expected an even number (at most 16) of on/off lengths in pt, e.g. [4, 2]");
            std::vector<double> d;
            for (const auto& e : *a) {
                const double v = r.quantity_of(e, "dash", quantity::page_length);
                if (!(v > 0 && v <= 100)) r.fail_at(e, "dash", "dash lengths must be > 0 and at most 100 pt");
                d.push_back(v);
            }
            cs.dash = d;
        } else {
            r.fail("dash", "expected a name (" + names_of(named_dashes()) + ") or an array of lengths in pt");
        }
    }
    if (r.has("width")) cs.width_pt = r.quantity(width_key());
    return cs;
}

namespace {
const std::vector<std::pair<std::string, render::marker_kind>>& marker_names() {
    static const std::vector<std::pair<std::string, render::marker_kind>> names{
        {"none", render::marker_kind::none},         {"circle", render::marker_kind::circle},
        {"square", render::marker_kind::square},     {"triangle", render::marker_kind::triangle},
        {"diamond", render::marker_kind::diamond},
    };
    return names;
}

key_decl marker_key() {
    std::vector<std::string> allowed;
    for (const auto& [name, v] : marker_names()) allowed.push_back(name);
    return choice_key("marker", "none", std::move(allowed), "a filled marker of the curve's colour on every point, in the legend too");
}
key_decl marker_size_key() {
    return with_allowed(number_key("marker_size", "number", quantity::page_length, 4.0, 0.5, 50, "the markers' size across"),
                        "0.5 to 50 pt; needs a marker");
}
key_decl line_key() {
    return with_allowed(boolean_key("line", true, "join the points by the curve's line; false: the markers alone"), "false needs a marker");
}
}  // namespace

std::vector<key_decl> point_mark_keys() { return {marker_key(), marker_size_key(), line_key()}; }

point_marks read_point_marks(const table_reader& r) {
    point_marks m;
    const std::string name = r.choice(marker_key());
    for (const auto& [n, v] : marker_names())
        if (n == name) m.marker = v;
    if (r.has("marker_size") && m.marker == render::marker_kind::none)
        r.fail("marker_size", "sizes no marker; give marker = \"circle\" (or square, triangle, diamond) too");
    m.size_pt = r.quantity(marker_size_key());
    m.line = r.boolean(line_key());
    if (!m.line && m.marker == render::marker_kind::none)
        r.fail("line", "false without a marker would draw nothing; give marker = \"circle\" (or square, triangle, diamond) too");
    return m;
}

render::stroke stroke_of(const curve_style& cs, int series) {
    render::stroke s;
    s.series = series;
    s.c = cs.color;
    s.dash_pt = cs.dash;
    s.width_pt = cs.width_pt;
    return s;
}

}  // namespace kyvadlo::scene::panels
