// Square markers written straight into image pixels: exact areas, the clip, OVER compositing,
// and the fall-back to Cairo's own path where they do not apply.
#include "render/raster_squares.hpp"

#include "image_probe.hpp"

#include <doctest/doctest.h>

#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace kyvadlo;
using test::image;

TEST_CASE("raster squares: each pixel covered by its exact area, clipped, composited over") {
    image im(20, 20);
    const render::rect all{0, 0, 20, 20};
    // A 1.5 x 1.5 square centred at (5.25, 5.5): x over [4.5, 6), y over [4.75, 6.25).
    REQUIRE(render::raster_squares(im.cr, {{5.25, 5.5}}, 1.5, {0, 0, 1, 1}, all));
    CHECK((im.at(4, 4) >> 24) == std::lround(255 * 0.5 * 0.25));  // half a column, a quarter row
    CHECK((im.at(5, 5) >> 24) == 255);
    CHECK((im.at(5, 6) >> 24) == std::lround(255 * 0.25));
    CHECK((im.at(4, 5) & 255) == std::lround(255 * 0.5));  // premultiplied blue
    CHECK(im.at(7, 5) == 0);
    CHECK(im.sum(24) == doctest::Approx(2.25).epsilon(0.01));  // the whole area, to 8-bit rounding
    // Clipped to x < 5: only [4.5, 5) of the columns is left.
    image clipped(20, 20);
    REQUIRE(render::raster_squares(clipped.cr, {{5.25, 5.5}}, 1.5, {1, 0, 0, 1}, {0, 0, 5, 20}));
    CHECK(clipped.at(5, 5) == 0);
    CHECK(clipped.sum(24) == doctest::Approx(0.75).epsilon(0.02));
    // Over an opaque background: half-transparent red over white at full coverage.
    image over(4, 4);
    cairo_set_source_rgb(over.cr, 1, 1, 1);
    cairo_paint(over.cr);
    REQUIRE(render::raster_squares(over.cr, {{2, 2}}, 2, {1, 0, 0, 0.5}, {0, 0, 4, 4}));
    CHECK(over.at(1, 1) == 0xFFFF7F7Fu);  // alpha 0.5 is 128 of 255: green, blue 255 (255 - 128) / 255 = 127
    CHECK(over.at(0, 0) == 0xFFFFFFFFu);
    // Scaled: 2 device pixels a unit.
    image scaled(20, 20);
    cairo_scale(scaled.cr, 2, 2);
    REQUIRE(render::raster_squares(scaled.cr, {{3, 3}}, 1, {0, 0, 0, 1}, {0, 0, 10, 10}));
    CHECK(scaled.sum(24) == doctest::Approx(4.0));
    CHECK((scaled.at(5, 5) >> 24) == 255);
    CHECK(scaled.at(4, 4) == 0);
}

TEST_CASE("raster squares: not applied to vector surfaces, rotated pages or pushed groups") {
    cairo_surface_t* pdf = cairo_pdf_surface_create_for_stream(nullptr, nullptr, 100, 100);
    cairo_t* cr = cairo_create(pdf);
    CHECK_FALSE(render::raster_squares(cr, {{5, 5}}, 1, {0, 0, 0, 1}, {0, 0, 100, 100}));
    cairo_destroy(cr);
    cairo_surface_destroy(pdf);
    image rotated(20, 20);
    cairo_rotate(rotated.cr, 0.3);
    CHECK_FALSE(render::raster_squares(rotated.cr, {{5, 5}}, 1, {0, 0, 0, 1}, {0, 0, 20, 20}));
    image grouped(20, 20);
    cairo_push_group(grouped.cr);
    CHECK_FALSE(render::raster_squares(grouped.cr, {{5, 5}}, 1, {0, 0, 0, 1}, {0, 0, 20, 20}));
    cairo_pattern_destroy(cairo_pop_group(grouped.cr));
    CHECK(rotated.sum(24) == 0);
}

TEST_CASE("raster squares: small squares (three pixels each way, done four pixels a row at once) as the general path draws them") {
    // The same squares, shifted by whole pixels, over the same translucent background: in the
    // middle of the surface they take the four-pixel path, against its right edge (no room for
    // four pixels) the general one. Every byte around them must agree. Sizes and positions in
    // binary fractions, so that both copies' coordinates are exact.
    const int w = 40, h = 12, shift = 28;
    for (double size : {0.375, 1.0, 1.3125, 2.0})
        for (double fx : {-0.5, -0.375, 0.0, 0.25, 0.5})
            for (double fy : {0.0, 0.3125, 0.5, 0.875}) {
                CAPTURE(size);
                CAPTURE(fx);
                CAPTURE(fy);
                image im(w, h);
                cairo_set_source_rgba(im.cr, 0.2, 0.6, 0.9, 0.7);
                cairo_paint(im.cr);
                const render::point right{w - 1.5 + fx, 5.5 + fy}, left{right.x - shift, right.y};
                REQUIRE(render::raster_squares(im.cr, {left, right}, size, {0.9, 0.3, 0.1, 0.6}, {0, 0, w, h}));
                int differ = 0, touched = 0;
                for (int y = 0; y < h; ++y)
                    for (int x = w - 5 - shift; x < w - shift; ++x) {
                        differ += im.at(x, y) != im.at(x + shift, y);
                        touched += im.at(x, y) != im.at(0, 0);
                    }
                CHECK(differ == 0);
                CHECK(touched > 0);
            }
}

TEST_CASE("raster squares: the portable path (builds without SSE2) gives the same bytes") {
    // Random clouds of squares from under a pixel to several, overlapping, over a translucent
    // background, with a clip and a scaled CTM: every pixel of the two surfaces agrees.
    std::uint64_t state = 12345;
    auto uniform = [&] {  // splitmix64: the same numbers on every machine
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) * 0x1p-53;
    };
    for (int round = 0; round < 40; ++round) {
        CAPTURE(round);
        const int w = 64, h = 48;
        const double size = 0.2 + 3.5 * uniform(), scale = 0.5 + 2.0 * uniform(), alpha = uniform();
        std::vector<render::point> centres;
        for (int i = 0; i < 300; ++i) centres.push_back({(w + 4) * uniform() / scale - 2, (h + 4) * uniform() / scale - 2});
        const render::rect clip{1.5 / scale, 0.75 / scale, (w - 4) / scale, (h - 2) / scale};
        image fast(w, h), portable(w, h);
        for (auto* im : {&fast, &portable}) {
            cairo_set_source_rgba(im->cr, 0.2, 0.6, 0.9, 0.7);
            cairo_paint(im->cr);
            cairo_scale(im->cr, scale, scale);
        }
        REQUIRE(render::raster_squares(fast.cr, centres, size, {0.9, 0.3, 0.1, alpha}, clip));
        REQUIRE(render::raster_squares_portable(portable.cr, centres, size, {0.9, 0.3, 0.1, alpha}, clip));
        int differ = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) differ += fast.at(x, y) != portable.at(x, y);
        CHECK(differ == 0);
    }
}
