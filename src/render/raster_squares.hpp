// Square markers written straight into an image surface's pixels: a phase flow's cloud of ten
// thousand squares a frame costs Cairo far more as one path (it first works out the union of
// every square) than their few pixels each are worth.
#pragma once

#include "render/color.hpp"
#include "render/draw.hpp"
#include "render/figure.hpp"
#include "render/tile_damage.hpp"

#include <cairo.h>

#include <vector>

namespace kyvadlo::render {

// Squares of side `size` (user units) centred on `centres` (user space), in colour `c`, clipped
// to `clip` (user space). Each pixel is covered by the exact area of its overlap with the square
// and the clip, and the colour is composited over it (OVER, premultiplied 8-bit ARGB, rounded
// to nearest): the same bytes every time, on every machine. Returns false and draws nothing
// where this does not apply: a target other than an ARGB32 image surface, a group pushed, a
// device offset or scale, or a rotated or skewed CTM; the caller fills with Cairo then. With
// `damage`, each square's pixels are marked in it.
bool raster_squares(cairo_t* cr, const std::vector<point>& centres, double size, color c, const rect& clip,
                    tile_damage* damage = nullptr);

// The same without the SSE2 path for small squares: what a build without SSE2 draws with, and
// what the tests compare raster_squares to.
bool raster_squares_portable(cairo_t* cr, const std::vector<point>& centres, double size, color c, const rect& clip,
                             tile_damage* damage = nullptr);

}  // namespace kyvadlo::render
