// How one curve of a panel looks, as a scene writes it: `label`, `color`, `dash`, `width`.
// Every panel kind with curves declares these keys once through curve_style_keys() and reads
// them with read_curve_style(), so that a curve is styled alike in every kind.
#pragma once

#include "render/color.hpp"
#include "render/figure.hpp"
#include "render/style.hpp"
#include "scene/keys.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::scene {
class table_reader;
}

namespace kyvadlo::scene::panels {

struct curve_style {
    std::string label;                         // markup; empty: not in the legend
    std::optional<render::color> color;        // unset: the style's palette by series
    std::optional<std::vector<double>> dash;   // pt; {} solid; unset: the style's dash cycle
    std::optional<double> width_pt;            // unset: the style's line width
};

// label, color, dash, width.
std::vector<key_decl> curve_style_keys();
// A table of those keys for one named curve of a kind (`variational = { color = "red" }`).
key_decl curve_table_key(std::string name, std::string meaning);
// That table's style, or the style's defaults when the table is absent.
curve_style read_curve_table(const table_reader& r, std::string_view name);
// A colour key of `r` (#rrggbb, #rrggbbaa or a name), unset when absent.
std::optional<render::color> read_color(const table_reader& r, std::string_view key);
// Reads those four keys of `r`; `label` checked as markup.
curve_style read_curve_style(const table_reader& r);
// A curve of measured points may mark each point: `marker` (none, circle, square, triangle,
// diamond), `marker_size` and `line` (false: the markers alone). Declared here once; only the kinds whose
// curves are points (data) take them: a computed curve's points are a few a pixel, where
// markers would merge into a thick smear.
struct point_marks {
    render::marker_kind marker = render::marker_kind::none;
    double size_pt = 0;  // across (read_point_marks: the declared default without one)
    bool line = true;
};
std::vector<key_decl> point_mark_keys();
// Reads those keys of `r`; `line = false` without a marker is an error (nothing would show).
point_marks read_point_marks(const table_reader& r);

// The stroke of a curve of series index `series`: what `cs` sets, the rest from the style's
// palette and dash cycle at draw time.
render::stroke stroke_of(const curve_style& cs, int series);

}  // namespace kyvadlo::scene::panels
