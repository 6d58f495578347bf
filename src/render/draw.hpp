// Drawing a described figure onto any cairo_t* (one code path for every format).
#pragma once

#include "render/figure.hpp"
#include "render/style.hpp"
#include "render/surface.hpp"
#include "render/tile_damage.hpp"

#include <cairo.h>

#include <string>
#include <vector>

namespace kyvadlo::render {

void draw_figure(cairo_t* cr, const figure& fig, const style& st);
// The figure drawn as a file of format f on page p (surface.hpp).
std::string figure_bytes(format f, const page& p, const figure& fig, const style& st);

// A rectangle on the page.
struct rect {
    double x = 0, y = 0, w = 0, h = 0;  // pt, top left origin
};

// Where a panel's legend is drawn: its box (w = 0: none), its entries' columns, and whether an
// outside-right legend went above the plot (legend_place.cpp).
struct legend_layout {
    rect box;
    int columns = 1;
    bool above = false;
};
// Where each panel's contents lie on the page (from draw_fixed, for draw_moving): the plot of a
// panel with axes, the area below its title for a diagram; and where its legend is.
struct figure_layout {
    std::vector<rect> plots;
    std::vector<legend_layout> legends;  // each panel's
};

// The layout draw_fixed would draw, computed without drawing.
figure_layout lay_out_figure(const figure& fig, const style& st);

// draw_figure in two parts, for animations: draw_fixed paints the background and everything of
// every panel but its moving layers (layer::moving); draw_moving draws the moving layers
// (and the legend of a panel that has them) over what draw_fixed drew, from the same layout.
// A figure whose fixed parts stay the same can be drawn fixed once and moving per frame over a
// copy of it, with the same bytes as draw_figure.
figure_layout draw_fixed(cairo_t* cr, const figure& fig, const style& st);
// With `damage` (of the target surface's size in device pixels), every pixel draw_moving may
// change is marked in it as it draws: a box for each moving layer (for each marker of a layer
// of markers alone, the exact pixels of a square written straight into an image surface),
// clipped to its plot, and one for each legend drawn with them, a pixel wider for
// anti-aliasing. Outside the marked tiles the page is left as it was, so an animation's frame
// differs from its background only there.
// `cover`: the figure's cover as draw_cover_contents draws it, drawn once for many frames.
void draw_moving(cairo_t* cr, const figure& fig, const style& st, const figure_layout& layout, tile_damage* damage = nullptr,
                 cairo_surface_t* cover = nullptr);

}  // namespace kyvadlo::render
