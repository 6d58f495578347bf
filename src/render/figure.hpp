// A figure described as plain data: panels, their axes and layers. The scene stage builds it
// from simulation results; draw_figure() renders it onto any cairo_t*.
#pragma once

#include "render/color.hpp"

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace kyvadlo::render {

struct point {
    double x = 0.0, y = 0.0;
};
using polyline = std::vector<point>;

enum class axis_scale { linear, log };
enum class tick_kind { automatic, pi, degrees };

// Major ticks a scene sets itself (an axis's ticks = { step, values, minor }), labelled as the
// axis's tick_kind says; unset, they are chosen for the range.
struct tick_rule {
    double step = 0;             // > 0: major ticks at the multiples of step
    std::vector<double> values;  // not empty: major ticks at these values only
    int minor = 0;               // minor ticks between two major ones
};

struct axis {
    double min = 0.0, max = 1.0;
    axis_scale scale = axis_scale::linear;
    tick_kind ticks = tick_kind::automatic;
    std::string label;  // Pango markup
    tick_rule rule{};
};

// How a curve is stroked; unset members come from the style's palette by series index.
struct stroke {
    std::optional<color> c;
    std::optional<double> width_pt;
    std::optional<std::vector<double>> dash_pt;
    int series = 0;  // index into the style's palette and dash cycle
};

enum class marker_kind { none, circle, square, triangle, diamond };

// Curves in data coordinates, all stroked alike. Arrows (if any) show the direction of
// increasing index along each curve; markers sit on every n-th point.
struct line_layer {
    std::vector<polyline> lines;
    stroke s;
    std::string legend;   // markup; empty: not in the legend
    int arrows_per_line = 0;
    marker_kind marker = marker_kind::none;
    int marker_every = 1;        // a marker on every n-th point
    int marker_first = 0;        // ... starting at this one
    double marker_size_pt = 4;   // across, pt
    bool line = true;            // false: markers only
};

// The phase plane's field of a damped oscillator, x' = y, y' = -k s(x) - c y, with s(x) = sin x
// (the pendulum) or x (linear): given by its coefficients, so that the figure stays data.
struct oscillator_field {
    double k = 1, c = 0;
    bool linear = false;
    point at(point q) const { return {q.y, -k * (linear ? q.x : std::sin(q.x)) - c * q.y}; }
};

// Level curves of a function sampled on a regular grid, by marching squares.
struct grid2d {
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
    int nx = 2, ny = 2;          // samples in x and y (>= 2)
    std::vector<double> values;  // row-major, values[j * nx + i] at (x_i, y_j)
};
struct contour_layer {
    grid2d grid;
    std::vector<double> levels;
    stroke s;
    std::string legend;
    // The direction of motion along the curves, for their arrows; none: no arrows.
    std::optional<oscillator_field> direction;
    int arrows_per_curve = 0;
    bool inline_labels = false;  // the level's value on each curve, on a cut-out background
    // The curves of each level (contour.hpp's trace_levels), traced once when the layer is
    // built, for every format to draw; empty: traced when drawn.
    std::vector<std::vector<polyline>> lines;
};

// Arrows of a vector field at grid points, scaled to fit the cell.
struct quiver_layer {
    std::vector<point> at;
    std::vector<point> vec;
    stroke s;
};

// A heat map of a sampled function: one cell per grid sample, coloured by the style's colour
// map over [v_min, v_max], with a colour bar beside the plot.
struct heatmap_layer {
    grid2d grid;
    double v_min = 0, v_max = 1;
    std::string bar_label;  // markup; the colour bar's label
};

// Streamlines of a vector field, seeded on a regular grid and traced both ways, with an arrow
// at the middle of each.
struct streamline_layer {
    oscillator_field field;
    int seeds_x = 12, seeds_y = 8;
    stroke s;
};

// A filled polygon in data coordinates.
struct fill_layer {
    polyline outline;
    color fill;
};

// Text at a data position; anchor (0..1, 0..1) is the point of the text's box placed there.
struct text_layer {
    point at;
    std::string markup;
    double anchor_x = 0.5, anchor_y = 0.5;
    double size_pt = 0;  // 0: the style's font size
    bool boxed = false;  // white box behind (inline contour labels)
    std::optional<color> c;  // unset: the style's foreground
};

// An arrow in data coordinates, its head at `to`; the text (if any) at its tail, anchored at
// (anchor_x, anchor_y) of its box, or, unset, on the side away from the arrow.
struct arrow_layer {
    point from, to;
    stroke s;
    std::string markup;
    std::optional<std::array<double, 2>> anchor;
};

// A reference line at x = lo (vertical) or y = lo across the whole plot, or with lo < hi a
// band between the two values filled with `fill`. The label (if any) sits inside the plot at
// the line's top (vertical) or right end, or at the band's top left.
struct span_layer {
    bool vertical = false;
    double lo = 0, hi = 0;
    stroke s;          // the line
    color fill{0.5, 0.5, 0.5, 0.2};  // the band
    std::string markup;
    std::string legend;  // a line's entry in the legend; empty: none
};

// A 3-D surface z(x, y) with shading, a mesh, an axes box and an optional cutting plane.
struct surface_layer {
    grid2d grid;
    double z_min = 0, z_max = 1;
    std::optional<double> plane_z;  // the horizontal cutting plane
    std::string plane_label;        // markup
    double azimuth_deg = -37.5, elevation_deg = 30;  // MATLAB's default 3-D view
    std::string x_label, y_label, z_label;
    tick_kind x_ticks = tick_kind::automatic, y_ticks = tick_kind::automatic;
    int mesh_every = 4;  // draw every n-th grid line of the mesh
};

// Pendulum rig diagrams (Figures 2.1 and 5.1), in metres with y down from the pivot.
struct rig_layer {
    enum class kind { simple, double_pendulum } which = kind::simple;
    double l1 = 1, l2 = 1;        // rod lengths, m
    double phi = 0.6, gamma = 0.3;  // angles, rad
    bool forces = true;           // F_g, F_gR, F_gT, T (simple only)
    bool axes = true;             // x right, y down
    // Label markup by key; a missing key gets its default (the key in italics or with a
    // subscript). Keys: O R l m phi Fg FgR FgT T x y (simple); O l1 l2 m1 m2 phi gamma x y (double).
    std::map<std::string, std::string> labels;
};

// What a panel holds. Data layers are drawn in the plot's coordinates; a surface or a rig fills
// the panel's area (a panel of them alone shows no axes).
using layer_content = std::variant<line_layer, contour_layer, quiver_layer, fill_layer, text_layer,
                                   heatmap_layer, streamline_layer, surface_layer, rig_layer, arrow_layer, span_layer>;

// One item of a panel, and whether it changes from frame to frame (animations): still layers
// are drawn under the frame, ticks, labels and title, with the background, and the moving ones
// over them in every frame (draw_fixed / draw_moving), each pass in the panel's order.
struct layer {
    layer_content content;
    bool moving = false;
    template <class T>
        requires std::is_constructible_v<layer_content, T&&>
    layer(T&& c, bool moves = false) : content(std::forward<T>(c)), moving(moves) {}
};

struct panel {
    // Position within the figure as fractions of its inner area: x, y from the top left.
    double left = 0, top = 0, width = 1, height = 1;
    axis x, y;
    bool axes_shown = true;     // false: a diagram (rig, surface) without the 2-D frame
    bool equal_aspect = false;  // one data unit the same length in x and y
    bool frame = true;          // false: data coordinates without frame, ticks, grid or labels
    std::string title;          // markup
    std::string letter;         // "(a)", ... at the panel's top left; empty: none
    // best: inside the plot where it covers the least (legend_place.cpp)
    enum class legend_pos { none, top_left, top_right, bottom_left, bottom_right, outside_right, best } legend = legend_pos::none;
    std::vector<layer> layers;
};

// Text placed on the page rather than in a panel: (x, y) are fractions of the page from its top
// left, anchor as for text_layer.
struct page_text {
    std::string markup;
    double x = 0.5, y = 0.5;
    double anchor_x = 0.5, anchor_y = 0.5;
    double size_pt = 0;          // 0: the style's font size
    std::optional<color> c;      // unset: the style's foreground
    color box{0, 0, 0, 0};       // alpha > 0: a padded box behind the text
    double alpha = 1;            // the whole item's opacity (fading in and out)
    bool moving = false;         // animations: changes from frame to frame (drawn by draw_moving)
};

// The page covered by a colour with text over it, all at `alpha` (an animation's title card).
struct page_cover {
    color fill;
    std::vector<page_text> texts;
    double alpha = 1;
};

struct figure {
    double width_pt = 425, height_pt = 283;  // 15 cm x 10 cm
    std::string title;                       // markup; not empty: drawn above the panels
    double title_size_pt = 0;                // 0: 1.25 times the style's title_font_size
    std::vector<panel> panels;
    // Drawn over the panels; animations draw the moving ones by draw_moving, the others with the
    // background.
    std::vector<page_text> texts;
    std::optional<page_cover> cover;  // drawn last, by draw_moving
    // Not drawn: what the builder has to say about the figure (a chaotic motion's
    // predictability horizon, ...), printed by the command line.
    std::vector<std::string> notes;
    // Not drawn: what in the scene did not come out as asked ("FILE:LINE:COLUMN: ..."), printed
    // by the command line as warnings.
    std::vector<std::string> warnings;
};

}  // namespace kyvadlo::render
