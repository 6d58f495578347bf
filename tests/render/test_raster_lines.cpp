// Lines written straight into image pixels: their ink, their edges, the union where segments
// meet, the clip, the damage they mark, agreement with Cairo's own stroke, and the fall-back
// where they do not apply.
#include "render/raster_lines.hpp"

#include "image_probe.hpp"

#include <doctest/doctest.h>

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <vector>

using namespace kyvadlo;
using test::image;

TEST_CASE("raster lines: a line's edges and its ink") {
    // Two pixels wide along the boundary of rows 4 and 5: rows 4 and 5 covered, 3 and 6 not.
    image flat(40, 12);
    REQUIRE(render::raster_lines(flat.cr, {{{10, 5}, {30, 5}}}, 2, {0, 0, 1, 1}, {0, 0, 40, 12}));
    CHECK(flat.alpha(20, 4) == 255);
    CHECK(flat.alpha(20, 5) == 255);
    CHECK(flat.alpha(20, 3) == 0);
    CHECK(flat.alpha(20, 6) == 0);
    CHECK((flat.at(20, 4) & 255) == 255);  // premultiplied blue
    CHECK(flat.alpha(2, 5) == 0);          // nothing past the round cap
    // A line centred on a pixel row's middle: half of each neighbouring row.
    image mid(40, 12);
    REQUIRE(render::raster_lines(mid.cr, {{{10, 5.5}, {30, 5.5}}}, 2, {0, 0, 0, 1}, {0, 0, 40, 12}));
    CHECK(mid.alpha(20, 5) == 255);
    CHECK(std::abs(mid.alpha(20, 4) - 128) <= 1);
    CHECK(std::abs(mid.alpha(20, 6) - 128) <= 1);
    // At any angle and width and sub-pixel position, the ink is the capsule's area: length
    // times width plus the caps' disc; a line under a pixel wide carries its width too.
    for (double width : {0.4, 1.0, 1.7, 3.0})
        for (double angle : {0.0, 0.3, 0.7854, 1.2, 1.5708})
            for (double shift : {0.0, 0.25, 0.5}) {
                CAPTURE(width);
                CAPTURE(angle);
                CAPTURE(shift);
                image im(80, 80);
                const double len = 40, cx = 40 + shift, cy = 40 + 0.5 * shift, dx = 0.5 * len * std::cos(angle), dy = 0.5 * len * std::sin(angle);
                REQUIRE(render::raster_lines(im.cr, {{{cx - dx, cy - dy}, {cx + dx, cy + dy}}}, width, {0, 0, 0, 1}, {0, 0, 80, 80}));
                const double r = 0.5 * width;
                CHECK(im.ink() == doctest::Approx(len * width + std::numbers::pi * r * r).epsilon(width < 1 ? 0.05 : 0.02));
            }
}

TEST_CASE("raster lines: where segments meet, a pixel is covered once, as one stroke covers it") {
    // A half-transparent polyline doubling back on itself: no pixel darker than one layer.
    image im(40, 40);
    REQUIRE(render::raster_lines(im.cr, {{{5, 20}, {35, 20}, {6, 21}, {30, 30}}}, 3, {1, 0, 0, 0.5}, {0, 0, 40, 40}));
    int darkest = 0;
    for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) darkest = std::max(darkest, im.alpha(x, y));
    CHECK(darkest == 128);
    // Two runs of one stroke (a polyline broken at a gap) are one union as well.
    image two(40, 40);
    REQUIRE(render::raster_lines(two.cr, {{{5, 20}, {35, 20}}, {{20, 5}, {20, 35}}}, 3, {1, 0, 0, 0.5}, {0, 0, 40, 40}));
    CHECK(two.alpha(20, 20) == 128);
}

TEST_CASE("raster lines: clipped, composited over, scaled, and the damage they mark") {
    image clipped(40, 12);
    REQUIRE(render::raster_lines(clipped.cr, {{{5, 5}, {35, 5}}}, 2, {0, 0, 0, 1}, {0, 0, 20.5, 12}));
    CHECK(clipped.alpha(19, 5) == 255);
    CHECK(std::abs(clipped.alpha(20, 5) - 128) <= 1);  // half the column inside the clip
    CHECK(clipped.alpha(21, 5) == 0);
    image over(10, 10);
    cairo_set_source_rgb(over.cr, 1, 1, 1);
    cairo_paint(over.cr);
    REQUIRE(render::raster_lines(over.cr, {{{0, 5}, {10, 5}}}, 2, {1, 0, 0, 0.5}, {0, 0, 10, 10}));
    CHECK(over.at(5, 4) == 0xFFFF7F7Fu);  // as raster_squares: green and blue 255 (255 - 128) / 255
    CHECK(over.at(5, 2) == 0xFFFFFFFFu);
    image scaled(40, 40);
    cairo_scale(scaled.cr, 2, 2);
    REQUIRE(render::raster_lines(scaled.cr, {{{5, 10}, {15, 10}}}, 1, {0, 0, 0, 1}, {0, 0, 20, 20}));
    CHECK(scaled.ink() == doctest::Approx(20 * 2 + std::numbers::pi).epsilon(0.03));
    // Every pixel changed lies in a marked tile, and a long diagonal marks far fewer tiles than
    // its box holds.
    image big(320, 320);
    render::tile_damage damage(320, 320);
    REQUIRE(render::raster_lines(big.cr, {{{10, 10}, {310, 300}}}, 2, {0, 0, 0, 1}, {0, 0, 320, 320}, &damage));
    std::vector<bool> marked(100, false);
    int tiles = 0;
    for (const auto& b : damage.runs())
        for (int j = b.y0 / 32; j * 32 < b.y1; ++j)
            for (int i = b.x0 / 32; i * 32 < b.x1; ++i) marked[std::size_t(j * 10 + i)] = true, ++tiles;
    int outside = 0;
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 320; ++x) outside += big.alpha(x, y) != 0 && !marked[std::size_t(y / 32 * 10 + x / 32)];
    CHECK(outside == 0);
    CHECK(tiles < 40);
}

TEST_CASE("raster lines: within a step of Cairo's own stroke") {
    // Random polylines shaped like a trail (turns of up to 60 degrees), widths from under a
    // pixel to several: the ink agrees with Cairo's to a few per cent, and no pixel differs by
    // more than a fifth of full coverage. (Where a polyline doubles back within a pixel of
    // itself, a pixel takes the larger of two coverages where the union is more: lighter there.)
    std::uint64_t state = 2718281828;
    const auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) / double(1ull << 53);
    };
    for (int trial = 0; trial < 12; ++trial) {
        CAPTURE(trial);
        const double width = 0.6 + 3 * next();
        std::vector<render::point> pts{{20 + 10 * next(), 20 + 60 * next()}};
        double heading = 6.3 * next();
        for (int k = 0; k < 6; ++k) {
            heading += (next() - 0.5) * 2.1;
            const double step = 6 + 8 * next();
            pts.push_back({std::clamp(pts.back().x + step * std::cos(heading), 5.0, 95.0), std::clamp(pts.back().y + step * std::sin(heading), 5.0, 95.0)});
        }
        image mine(100, 100), cairo(100, 100);
        REQUIRE(render::raster_lines(mine.cr, {pts}, width, {0, 0, 0, 1}, {0, 0, 100, 100}));
        cairo_set_line_width(cairo.cr, width);
        cairo_set_line_join(cairo.cr, CAIRO_LINE_JOIN_ROUND);
        cairo_set_line_cap(cairo.cr, CAIRO_LINE_CAP_ROUND);
        cairo_move_to(cairo.cr, pts[0].x, pts[0].y);
        for (std::size_t k = 1; k < pts.size(); ++k) cairo_line_to(cairo.cr, pts[k].x, pts[k].y);
        cairo_stroke(cairo.cr);
        CHECK(mine.ink() == doctest::Approx(cairo.ink()).epsilon(width < 1 ? 0.12 : 0.04));
        int worst = 0;
        for (int y = 0; y < 100; ++y)
            for (int x = 0; x < 100; ++x) worst = std::max(worst, std::abs(mine.alpha(x, y) - cairo.alpha(x, y)));
        CHECK(worst <= 48);
    }
}

TEST_CASE("raster lines: dashes as Cairo cuts them, their ends butt") {
    // A pattern of 4 on, 2 off along a 20-unit line from x = 0: pieces [0, 4], [6, 10],
    // [12, 16], [18, 20]; restarted for each run; an odd count repeats with on and off swapped.
    const render::rect all{-100, -100, 300, 300};
    const auto pieces = render::dash_pieces({{0, 0}, {10, 0}, {20, 0}}, {4, 2}, all);
    REQUIRE(pieces.size() == 4);
    CHECK(pieces[1].front().x == doctest::Approx(6));
    CHECK(pieces[1].back().x == doctest::Approx(10));
    CHECK(pieces[1].size() == 2);  // a dash ending on a corner holds it once
    CHECK(pieces[2].size() == 2);
    CHECK(pieces[3].front().x == doctest::Approx(18));
    CHECK(pieces[3].back().x == doctest::Approx(20));
    const auto odd = render::dash_pieces({{0, 0}, {12, 0}}, {3}, all);  // 3 on, 3 off
    REQUIRE(odd.size() == 2);
    CHECK(odd[1].front().x == doctest::Approx(6));
    CHECK(render::dash_pieces({{0, 0}, {10, 0}}, {0, 2}, all).empty());  // dashes of no length
    // A piece turning a corner keeps its corner.
    const auto corner = render::dash_pieces({{0, 0}, {3, 0}, {3, 3}}, {5, 1}, all);
    REQUIRE(corner.size() == 1);  // [0, 5] on, [5, 6] off
    CHECK(corner[0].size() == 3);
    // Butt ends: a dash from x = 10 to 30, 2 wide, covers columns 10..29 fully and nothing
    // past them; half a pixel past each end, half a column.
    image flat(40, 12);
    REQUIRE(render::raster_lines(flat.cr, {{{10, 5}, {30, 5}}}, 2, {0, 0, 0, 1}, {0, 0, 40, 12}, nullptr, render::line_end::butt));
    CHECK(flat.alpha(10, 5) == 255);
    CHECK(flat.alpha(29, 4) == 255);
    CHECK(flat.alpha(9, 5) == 0);
    CHECK(flat.alpha(30, 5) == 0);
    CHECK(flat.ink() == doctest::Approx(40).epsilon(0.01));
    image soft(40, 12);
    REQUIRE(render::raster_lines(soft.cr, {{{10.5, 5}, {30.5, 5}}}, 2, {0, 0, 0, 1}, {0, 0, 40, 12}, nullptr, render::line_end::butt));
    CHECK(std::abs(soft.alpha(10, 5) - 128) <= 1);
    CHECK(std::abs(soft.alpha(30, 5) - 128) <= 1);
    // Against Cairo's dashed stroke of a slanted polyline: the same ink to a few per cent.
    image mine(100, 100), cairo(100, 100);
    const std::vector<render::point> pts{{10, 10}, {60, 30}, {80, 90}};
    const std::vector<double> dash{6, 3};
    REQUIRE(render::raster_lines(mine.cr, render::dash_pieces(pts, dash, all), 1.5, {0, 0, 0, 1}, {0, 0, 100, 100}, nullptr,
                                 render::line_end::butt));
    cairo_set_line_width(cairo.cr, 1.5);
    cairo_set_line_join(cairo.cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cairo.cr, CAIRO_LINE_CAP_BUTT);
    cairo_set_dash(cairo.cr, dash.data(), 2, 0);
    cairo_move_to(cairo.cr, pts[0].x, pts[0].y);
    for (std::size_t k = 1; k < pts.size(); ++k) cairo_line_to(cairo.cr, pts[k].x, pts[k].y);
    cairo_stroke(cairo.cr);
    CHECK(mine.ink() == doctest::Approx(cairo.ink()).epsilon(0.04));
    int worst = 0;
    for (int y = 0; y < 100; ++y)
        for (int x = 0; x < 100; ++x) worst = std::max(worst, std::abs(mine.alpha(x, y) - cairo.alpha(x, y)));
    CHECK(worst <= 64);
}

TEST_CASE("raster lines: dashes far off the page are counted through, not cut; short and cornered dashes keep their ends") {
    // A run to 10^17 units away, dashed every 2 units: only the pieces near the box are cut (the
    // pattern is counted through beyond), in the same places as the whole walk would cut them.
    const render::rect box{0, 0, 40, 40};
    const auto far = render::dash_pieces({{10, 10}, {1e17, 10}}, {1, 1}, box);
    CHECK(far.size() < 40);
    REQUIRE(!far.empty());
    CHECK(far.front().front().x == doctest::Approx(10));
    const auto back = render::dash_pieces({{-1e9, 20}, {20, 20}}, {1.5, 0.5}, box);  // from far off into the box
    REQUIRE(!back.empty());
    CHECK(back.size() < 40);
    const double phase = std::fmod(back.back().front().x + 1e9, 2.0);  // a dash starts every 2 units from -1e9
    CHECK(std::min(phase, 2 - phase) == doctest::Approx(0).epsilon(1e-6).scale(1));
    CHECK(render::dash_pieces({{0, 0}, {1e308, 1e308}}, {1, 1}, box).size() < 60);  // its length past a double's range
    // A dash ending on a corner is square there: nothing of it past x = 10.
    image cornered(40, 20);
    REQUIRE(render::raster_lines(cornered.cr, render::dash_pieces({{0, 10}, {10, 10}, {20, 10}}, {4, 2}, box), 2, {0, 0, 0, 1},
                                 {0, 0, 40, 20}, nullptr, render::line_end::butt));
    CHECK(cornered.alpha(9, 9) == 255);
    CHECK(cornered.alpha(10, 9) == 0);
    // A dash 0.3 pixels long across a pixel's middle covers 0.3 of it, not more.
    image dot(10, 10);
    REQUIRE(render::raster_lines(dot.cr, {{{4.35, 5}, {4.65, 5}}}, 2, {0, 0, 0, 1}, {0, 0, 10, 10}, nullptr, render::line_end::butt));
    CHECK(std::abs(dot.alpha(4, 5) - std::lround(0.3 * 255)) <= 2);
    CHECK(dot.ink() == doctest::Approx(0.6).epsilon(0.05));
    // Repeated points at a run's ends keep its butt ends square.
    image repeated(40, 12);
    REQUIRE(render::raster_lines(repeated.cr, {{{10, 5}, {10, 5}, {30, 5}, {30, 5}}}, 2, {0, 0, 0, 1}, {0, 0, 40, 12}, nullptr,
                                 render::line_end::butt));
    CHECK(repeated.alpha(9, 5) == 0);
    CHECK(repeated.alpha(30, 5) == 0);
    CHECK(repeated.ink() == doctest::Approx(40).epsilon(0.01));
}

TEST_CASE("raster lines: points far off the page are clipped, not converted to integers that overflow") {
    image im(40, 40);
    REQUIRE(render::raster_lines(im.cr, {{{20, 20}, {1e300, -1e300}}, {{-1e300, 1e300}, {1e300, 1e300}}}, 2, {0, 0, 0, 1}, {0, 0, 40, 40}));
    CHECK(im.alpha(20, 20) > 0);
    REQUIRE(render::raster_lines(im.cr, {{{1e300, 1e300}}}, 1e300, {0, 0, 0, 1}, {0, 0, 40, 40}));
}

TEST_CASE("raster lines: not applied to vector surfaces, rotated or stretched pages, or pushed groups") {
    cairo_surface_t* pdf = cairo_pdf_surface_create_for_stream(nullptr, nullptr, 100, 100);
    cairo_t* cr = cairo_create(pdf);
    CHECK_FALSE(render::raster_lines(cr, {{{5, 5}, {50, 5}}}, 1, {0, 0, 0, 1}, {0, 0, 100, 100}));
    cairo_destroy(cr);
    cairo_surface_destroy(pdf);
    image rotated(20, 20);
    cairo_rotate(rotated.cr, 0.3);
    CHECK_FALSE(render::raster_lines(rotated.cr, {{{5, 5}, {15, 5}}}, 1, {0, 0, 0, 1}, {0, 0, 20, 20}));
    image stretched(20, 20);
    cairo_scale(stretched.cr, 2, 1);
    CHECK_FALSE(render::raster_lines(stretched.cr, {{{1, 5}, {8, 5}}}, 1, {0, 0, 0, 1}, {0, 0, 20, 20}));
    image grouped(20, 20);
    cairo_push_group(grouped.cr);
    CHECK_FALSE(render::raster_lines(grouped.cr, {{{5, 5}, {15, 5}}}, 1, {0, 0, 0, 1}, {0, 0, 20, 20}));
    cairo_pattern_destroy(cairo_pop_group(grouped.cr));
    CHECK(rotated.ink() + stretched.ink() == 0);
}
