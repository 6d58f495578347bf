// What the panel kinds of [[panel.curve]] tables (time-series, data) share: the curve tables
// themselves, each curve's look, and axis ranges fitted to the curves when a scene gives none.
#pragma once

#include "render/figure.hpp"
#include "scene/keys.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

#include <array>
#include <string>
#include <vector>

namespace kyvadlo::scene::panels {

// One [[panel.curve]] of a time-series or data panel.
struct curve_spec {
    file_loc loc;                       // the curve's table
    std::string name;                   // the curve as messages name it: its table, and its label
    std::string label;                  // markup; empty: not in the legend
    render::stroke stroke;              // colour, dash and width as given, else the style's by series
    // time-series
    std::string quantity;               // phi | dphi | gamma | dgamma | energy | energy-error
    std::array<double, 4> start{0, 0, 0, 0};  // phi0, dphi0, gamma0, dgamma0 (rad, rad/s)
    sim::model model;                   // the curve's own model, else the scene's
    sim::method how = sim::method::automatic;
    double tol = 1e-10;                 // adaptive methods' tolerance (and the default fixed step's)
    double step = 0;                    // fixed step of rk4 and symplectic, s; 0: from tol
    // data: the (x, y) rows of the file (those its `where` keeps), in its order, and their look
    std::vector<render::point> points;
    render::marker_kind marker = render::marker_kind::none;  // a marker on every point
    double marker_size_pt = 4;                               // across
    bool line = true;                                        // false: the markers only
};

// A time-series or data panel's own keys: its curves, and which axes fit their range to them.
struct curve_panel_options : panel_options {
    std::vector<curve_spec> curves;
    bool x_auto = false, y_auto = false;  // the axis's range from the curves (none given)
    double t0 = 0, t1 = 0;                // a data panel's computed curves run over [t0, t1], s
};

// The most curves one panel may have.
inline constexpr int max_panel_curves = 64;

// `curve`: an array of tables with the kind's `own` keys and the curve_style keys.
key_decl curve_key(std::vector<key_decl> own, std::string meaning);
// A reader for each [[panel.curve]] table (context "[[panel]] N, [[panel.curve]] M") with the keys of
// `decl` (the kind's curve_key), at least one; `locs` gets each table's place.
std::vector<table_reader> curve_tables(const table_reader& r, const key_decl& decl, std::vector<file_loc>& locs);
// The curve's label, colour, dash and width (read_curve_style); `series` picks the style's
// palette colour and dash pattern for what the table leaves out.
void read_curve_look(const table_reader& t, curve_spec& c, int series);
// The curve's markers and whether its line is drawn (read_point_marks; data and legend entries).
void read_curve_marks(const table_reader& t, curve_spec& c);
// A line layer of the curve's look (stroke, legend entry, markers), without points yet.
render::line_layer layer_of(const curve_spec& c);
// Whether axis `key` gives its own range (else it is fitted to the curves).
bool axis_has_range(const table_reader& r, const char* key);
// Sets out's x (with fit_x) and y (with fit_y) ranges to the finite points of its line
// layers, widened to whole steps of 1, 2 or 5 times a power of ten (whole decades on a log axis).
void fit_ranges(bool fit_x, bool fit_y, render::panel& out);
// Adds a line layer of each curve of `own` with its samples (samples[i] those of curve i, as
// computed or read), with a gap at each sample a log axis cannot show, fits the ranges `own`
// leaves to the curves, and warns in `fig` of each curve whose samples the axes lose
// (warn_curve_loss).
void add_curve_layers(const curve_panel_options& own, std::vector<render::polyline> samples, render::panel& out, render::figure& fig);

}  // namespace kyvadlo::scene::panels
