#include "scene/panels/panel_unit.hpp"

#include "scene/panels/curve_panel.hpp"
#include "scene/panels/curve_style.hpp"

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {

struct legend_options : panel_options {
    std::vector<curve_spec> entries;  // top to bottom
};

key_decl entry_key() {
    std::vector<key_decl> own = curve_style_keys();
    own.front() = {"label", "text", "", "required", "Pango markup", "the entry's text"};
    for (auto& k : point_mark_keys()) own.push_back(std::move(k));
    return {"entry", "array of tables", "", "required", fmt::format("1 to {} [[panel.entry]] tables", max_panel_curves),
            "the entries, top to bottom: a text beside a sample of a curve's look", std::move(own)};
}

void parse(const table_reader& r, panel_spec&, legend_options& own, const sim::model&) {
    const auto* n = r.node("entry");
    if (!n) r.fail("entry", "the panel needs at least one [[panel.entry]] table");
    const auto* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables() || arr->empty()) r.fail("entry", "expected [[panel.entry]] tables");
    if (arr->size() > std::size_t(max_panel_curves)) r.fail("entry", fmt::format("{} entries; at most {}", arr->size(), max_panel_curves));
    const auto keys = key_names(entry_key().keys);
    for (const auto& e : *arr) {
        const table_reader t = r.element("entry", *e.as_table(), own.entries.size() + 1, keys);
        if (!t.has("label")) t.fail("label", "required: an entry is its text");
        curve_spec c;
        c.loc = location_of(r.file(), e);
        read_curve_look(t, c, int(own.entries.size()));
        if (c.label.empty()) t.fail("label", "must not be empty");
        read_curve_marks(t, c);
        own.entries.push_back(std::move(c));
    }
}

// No axes: each entry is a line layer without points, which the legend box draws as its sample.
void build(const scene&, const panel_spec&, const legend_options& own, render::panel& out, render::figure&) {
    out.frame = false;
    out.legend = render::panel::legend_pos::top_left;
    for (const auto& c : own.entries) out.layers.emplace_back(layer_of(c));
}

}  // namespace

const panel_unit& legend_unit() {
    static const panel_unit u = make_unit(kind<legend_options>{
        .decl = {"legend", "A legend of its own, at the panel's top left: one key for the panels of a figure whose curves look alike.",
         {entry_key()},
         "[[panel]]\nkind = \"legend\"\n\n[[panel.entry]]\nlabel = \"dopri5\"\nmarker = \"circle\"\n\n"
         "[[panel.entry]]\nlabel = \"rk4\"\ncolor = \"#b2182b\"\ndash = \"dashed\"\nwidth = 1\nmarker = \"triangle\"\nline = false\n",
         "../tests/references/data-markers.png"},
        .parse = parse, .build = build});
    return u;
}

}  // namespace kyvadlo::scene::panels
