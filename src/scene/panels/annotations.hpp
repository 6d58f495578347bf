// Annotations of a panel with x and y axes, as a scene writes them in [[panel.annotation]]
// tables: text at a point, an arrow, a reference line, a shaded band. Declared and read here
// once for every kind whose keys include annotation_key(); drawn as text, arrow and span layers.
#pragma once

#include "core/error.hpp"
#include "render/figure.hpp"
#include "scene/keys.hpp"
#include "scene/panels/curve_style.hpp"

#include <array>
#include <string>
#include <vector>

namespace kyvadlo::scene {
class table_reader;
struct panel_spec;
}  // namespace kyvadlo::scene

namespace kyvadlo::scene::panels {

struct annotation {
    enum class shape { text, arrow, line, band } kind = shape::text;
    file_loc loc;                     // the annotation's table
    std::string text;                 // markup; the text, the arrow's tail text, the line's or band's label
    render::point at, from, to;       // data coordinates (text; arrow)
    std::optional<std::array<double, 2>> anchor;  // the point of the text's box at `at` (0..1 from the top left)
    bool vertical = false;            // line, band: x = ... (across x) rather than y = ...
    double lo = 0, hi = 0;            // line: lo = hi; band: lo < hi
    curve_style style;                // colour (a band's fill), dash, width; label: a line's legend entry
};

// [[panel.annotation]]: kind, text, at, anchor, from, to, x, y and the curve-style keys.
key_decl annotation_key();
// Reads the panel's annotations, in the units of its axes (read before: p.x, p.y).
std::vector<annotation> read_annotations(const table_reader& panel, const panel_spec& p);
// The annotations as layers of `out` (bands under the curves, the rest over them), and a
// warning in `fig` for each one that lies outside the axes.
void add_annotations(const panel_spec& p, render::panel& out, render::figure& fig);

}  // namespace kyvadlo::scene::panels
