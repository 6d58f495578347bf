// An ARGB32 image surface for the rasterisers' tests, and its pixels read back.
#pragma once

#include <cairo.h>

#include <cstdint>

namespace kyvadlo::test {

struct image {
    cairo_surface_t* s;
    cairo_t* cr;
    explicit image(int w, int h) : s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h)), cr(cairo_create(s)) {}
    ~image() {
        cairo_destroy(cr);
        cairo_surface_destroy(s);
    }
    image(const image&) = delete;
    image& operator=(const image&) = delete;
    int w() const { return cairo_image_surface_get_width(s); }
    int h() const { return cairo_image_surface_get_height(s); }
    std::uint32_t at(int x, int y) const {
        cairo_surface_flush(s);
        return reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(s) + y * cairo_image_surface_get_stride(s))[x];
    }
    int alpha(int x, int y) const { return int(at(x, y) >> 24); }
    // The sum of one channel (the bits at `shift`) over the image, in units of full pixels: with
    // shift 24, the ink.
    double sum(int shift) const {
        double total = 0;
        for (int y = 0; y < h(); ++y)
            for (int x = 0; x < w(); ++x) total += double((at(x, y) >> shift) & 255) / 255.0;
        return total;
    }
    double ink() const { return sum(24); }
};

}  // namespace kyvadlo::test
