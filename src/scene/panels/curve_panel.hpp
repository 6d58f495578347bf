// What the panel kinds of [[panel.curve]] tables (time-series, data) share: the curve tables
// themselves, each curve's look, and axis ranges fitted to the curves when a scene gives none.
#pragma once

#include "render/figure.hpp"
#include "scene/keys.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

#include <string>
#include <vector>

namespace kyvadlo::scene::panels {

// The most curves one panel may have.
inline constexpr int max_panel_curves = 64;

// `curve`: an array of tables with the kind's `own` keys and the curve_style keys.
key_decl curve_key(std::vector<key_decl> own, std::string meaning);
// A reader for each [[panel.curve]] table (context "[[panel]] N.curve") with the keys of
// `decl` (the kind's curve_key), at least one; `locs` gets each table's place.
std::vector<table_reader> curve_tables(const table_reader& r, const key_decl& decl, std::vector<file_loc>& locs);
// The curve's label, colour, dash and width (read_curve_style); `series` picks the style's
// palette colour and dash pattern for what the table leaves out.
void read_curve_look(const table_reader& t, curve_spec& c, int series);
// A line layer of the curve's look (stroke, legend entry, markers), without points yet.
render::line_layer layer_of(const curve_spec& c);
// Whether axis `key` gives its own range (else it is fitted to the curves).
bool axis_has_range(const table_reader& r, const char* key);
// Sets out's x (with p.x_auto) and y (with p.y_auto) ranges to the finite points of its line
// layers, widened to whole steps of 1, 2 or 5 times a power of ten (whole decades on a log axis).
void fit_ranges(const panel_spec& p, render::panel& out);

}  // namespace kyvadlo::scene::panels
