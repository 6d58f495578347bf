// What the rasterisers that write straight into an image surface (raster_squares,
// raster_lines) share: the surfaces they may write to, how much of a pixel an interval covers,
// and one colour composited OVER a premultiplied 8-bit ARGB pixel at a weight a of 255 (the
// colour's alpha times the pixel's coverage), rounded to nearest, as Cairo's own compositing
// rounds to within one step.
#pragma once

#include <cairo.h>

#include <algorithm>
#include <cstdint>

namespace kyvadlo::render {

// The ARGB32 image surface cr draws on and its CTM, where pixels may be written straight into
// it: no group pushed, no device offset or scale, an unrotated CTM of positive scales, OVER.
// Else nullptr, and the caller draws with Cairo.
inline cairo_surface_t* direct_target(cairo_t* cr, cairo_matrix_t& m) {
    cairo_surface_t* s = cairo_get_group_target(cr);
    if (s != cairo_get_target(cr) || cairo_surface_get_type(s) != CAIRO_SURFACE_TYPE_IMAGE ||
        cairo_image_surface_get_format(s) != CAIRO_FORMAT_ARGB32)
        return nullptr;
    double ox = 0, oy = 0, sx = 1, sy = 1;
    cairo_surface_get_device_offset(s, &ox, &oy);
    cairo_surface_get_device_scale(s, &sx, &sy);
    cairo_get_matrix(cr, &m);
    if (ox != 0 || oy != 0 || sx != 1 || sy != 1 || m.xy != 0 || m.yx != 0 || !(m.xx > 0) || !(m.yy > 0)) return nullptr;
    if (cairo_get_operator(cr) != CAIRO_OPERATOR_OVER) return nullptr;
    return s;
}

// The length of [a0, a1) within the pixel [i, i + 1): how much of a pixel column (or row) a
// clip or a square's side covers.
inline double pixel_overlap(double a0, double a1, int i) { return std::max(0.0, std::min(a1, i + 1.0) - std::max(a0, double(i))); }

// Two 8-bit channels in the low bytes of 16-bit lanes (mask 0x00FF00FF) blended: d keep + s a,
// divided by 255 rounded to nearest, lane by lane. With a + keep = 255 a lane holds at most
// 255 * 255 + 128 + 254 < 2^16: nothing carries into the next.
inline std::uint32_t blend2(std::uint32_t d, std::uint32_t s, std::uint32_t a, std::uint32_t keep) {
    const std::uint32_t t = d * keep + s * a + 0x00800080u;
    return ((t + ((t >> 8) & 0x00FF00FFu)) >> 8) & 0x00FF00FFu;
}

// The opaque colour as the two lane pairs blend2 takes: red and blue, alpha (255) and green.
struct lane_color {
    std::uint32_t rb = 0, ag = 0;
};

// Pixel d with the colour over it at weight a (1 to 255).
inline std::uint32_t over(std::uint32_t d, lane_color s, std::uint32_t a) {
    const std::uint32_t keep = 255 - a;
    return blend2(d & 0x00FF00FFu, s.rb, a, keep) | (blend2((d >> 8) & 0x00FF00FFu, s.ag, a, keep) << 8);
}

}  // namespace kyvadlo::render
