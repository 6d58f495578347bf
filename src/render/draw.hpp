// Drawing a described figure onto any cairo_t* (one code path for every format).
#pragma once

#include "render/figure.hpp"
#include "render/style.hpp"

#include <cairo.h>

#include <vector>

namespace kyvadlo::render {

void draw_figure(cairo_t* cr, const figure& fig, const style& st);

// Where each panel's data area lies on the page, pt (from draw_fixed, for draw_moving).
struct figure_layout {
    std::vector<double> plots;  // x, y, w, h of each panel in turn
};

// draw_figure in two parts, for animations: draw_fixed paints the background and everything of
// every panel but its moving layers (panel::fixed_layers); draw_moving draws the moving layers
// (and the legend of a panel that has them) over what draw_fixed drew, from the same layout.
// A figure whose fixed parts stay the same can be drawn fixed once and moving per frame over a
// copy of it, with the same bytes as draw_figure.
figure_layout draw_fixed(cairo_t* cr, const figure& fig, const style& st);
void draw_moving(cairo_t* cr, const figure& fig, const style& st, const figure_layout& layout);

}  // namespace kyvadlo::render
