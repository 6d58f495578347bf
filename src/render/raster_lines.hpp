// Lines, solid or dashed, written straight into an image surface's pixels: a video frame's
// moving trails, rods and traced curves. Cairo's rasteriser calls into pixman once for every
// pixel row a stroke spans, about 35 us for a rod across a 1080p frame whatever its width;
// these lines cost the pixels they cover.
#pragma once

#include "render/color.hpp"
#include "render/draw.hpp"
#include "render/figure.hpp"
#include "render/tile_damage.hpp"

#include <cairo.h>

#include <vector>

namespace kyvadlo::render {

// How a run's two ends look: round (a stroke's own caps) or cut square across at the end point
// (a dash's).
enum class line_end { round, butt };

// Each run of `runs` (user space, finite points) stroked `width` user units wide with round
// joins and `ends`, in colour `c`, clipped to `clip` (user space); the runs together are one
// stroke. A pixel is covered by the area of it that the band of its nearest segment's direction,
// at its centre's distance from that segment, cuts out: exact along a segment at any angle and
// width, close at the round ends. Where segments meet, a pixel takes the larger coverage, not
// the sum, as a stroke's union does. Composited OVER (premultiplied 8-bit ARGB, rounded to
// nearest): the same bytes every time. Returns false and draws nothing where
// this does not apply: a target other than an ARGB32 image surface, a group pushed, a device
// offset or scale, a CTM that is not the same scale both ways, or an operator other than OVER;
// the caller strokes with Cairo then. With `damage`, each row of pixels a run changes is
// marked in it.
bool raster_lines(cairo_t* cr, const std::vector<std::vector<point>>& runs, double width, color c, const rect& clip,
                  tile_damage* damage = nullptr, line_end ends = line_end::round);

// The pieces that dash pattern `dash` (lengths on and off in turn, repeated; user units) leaves
// of `run`, measured from its first point, as Cairo dashes a subpath at offset 0. Outside
// `within` (the clip, widened by the line's width) the pattern is only counted through, so that a
// point far off the page costs no more than one on it.
std::vector<std::vector<point>> dash_pieces(const std::vector<point>& run, const std::vector<double>& dash, const rect& within);

}  // namespace kyvadlo::render
