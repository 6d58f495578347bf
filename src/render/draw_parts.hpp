// Internal pieces of draw_figure, shared between its files.
#pragma once

#include "render/draw.hpp"
#include "render/figure.hpp"
#include "render/style.hpp"
#include "render/text.hpp"

#include <cairo.h>

#include <string>
#include <utility>
#include <vector>

namespace kyvadlo::render::detail {

// Data to page coordinates of a panel's plot area.
struct transform {
    axis xa, ya;
    rect plot;
    double fx(double x) const;
    double fy(double y) const;
    point operator()(point p) const { return {fx(p.x), fy(p.y)}; }
};

font body_font(const style& st);
font tick_font(const style& st);
font title_font(const style& st);

void set_color(cairo_t* cr, const color& c);
// Applies a stroke's colour, width and dash, resolving unset parts from the style.
void apply_stroke(cairo_t* cr, const stroke& s, const style& st);
color stroke_color(const stroke& s, const style& st);

// A filled arrow head with its tip at `tip`, pointing along (dx, dy) in page units.
void arrow_head(cairo_t* cr, point tip, double dx, double dy, double size);
// Strokes a polyline in page coordinates, breaking it at non-finite points.
void stroke_polyline(cairo_t* cr, const transform& tr, const polyline& pl);
// Strokes a polyline given in page coordinates, dropping points within 0.02 pt of the line.
void stroke_page_polyline(cairo_t* cr, const std::vector<point>& pts);
// Arrow heads at n evenly spaced arc-length positions of a page-space polyline.
void arrows_along(cairo_t* cr, const std::vector<point>& page_pts, int n, double size);

// A marker's path (filled by the caller) centred on c, `size` pt across.
void marker_path(cairo_t* cr, marker_kind m, point c, double size);

// Legends: an entry for each line or contour layer with a legend text.
struct legend_entry {
    stroke s;
    std::string label;
    marker_kind marker = marker_kind::none;
    double marker_size_pt = 0;
    bool line = true;
};
std::vector<legend_entry> legend_entries(const panel& p);
// Width and height of the legend box, pt.
// Width and height of the legend box, pt, its entries in `columns` columns (row by row).
std::pair<double, double> legend_size(cairo_t* cr, const std::vector<legend_entry>& entries, const style& st, int columns = 1);
// Where a panel's legend box lies on the page, in one column, inside the plot (best: where it
// covers the least) or beside it.
rect legend_box(cairo_t* cr, const panel& p, const std::vector<legend_entry>& entries, const rect& plot, const style& st);
// The legend of panel p as `where` lays it out (nothing for a box of no width).
void draw_legend(cairo_t* cr, const panel& p, const legend_layout& where, const style& st);

void draw_heatmap(cairo_t* cr, const transform& tr, const heatmap_layer& h, const style& st);
// The colour bar of a heat map in the strip right of the plot; returns nothing.
void draw_colorbar(cairo_t* cr, const rect& plot, const heatmap_layer& h, const style& st);
// Width the colour bar and its labels take right of the plot, pt.
double colorbar_width(cairo_t* cr, const heatmap_layer& h, const style& st);
void draw_streamlines(cairo_t* cr, const transform& tr, const streamline_layer& s, const style& st);

// Annotations: an arrow between two data points; a reference line or band across the plot.
void draw_arrow(cairo_t* cr, const transform& tr, const arrow_layer& a, const style& st);
void draw_span(cairo_t* cr, const transform& tr, const span_layer& s, const style& st);
// The device pixels of a page rectangle, a pixel wider each way for anti-aliasing, marked.
void mark_page(cairo_t* cr, tile_damage& damage, const rect& r);

// The figure's title at the top of `inner`; returns the height it takes (0 without a title).
double draw_page_title(cairo_t* cr, const figure& fig, const rect& inner, const style& st);
// The figure's still or moving page texts, in order; with `damage`, what each draws is marked in it.
void draw_page_texts(cairo_t* cr, const figure& fig, bool moving, const style& st, tile_damage* damage = nullptr);
// The figure's cover, if any, over the whole page (marked in `damage`): drawn afresh, or
// `drawn`, its contents as draw_cover_contents drew them onto a clear surface of the page's size.
void draw_page_cover(cairo_t* cr, const figure& fig, const style& st, tile_damage* damage = nullptr, cairo_surface_t* drawn = nullptr);
// The cover's fill and texts, opaque (its alpha is draw_page_cover's).
void draw_cover_contents(cairo_t* cr, const figure& fig, const style& st);

void draw_surface3d(cairo_t* cr, const surface_layer& s, const rect& area, const style& st);
void draw_rig(cairo_t* cr, const rig_layer& r, const rect& area, const style& st);

}  // namespace kyvadlo::render::detail
