// Every output format from one drawing; deterministic bytes; the formats agree.
#include "render/draw.hpp"
#include "render/surface.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

using namespace kyvadlo::render;

namespace {

figure small_figure() {
    figure f;
    f.width_pt = 200;
    f.height_pt = 140;
    panel p;
    p.x = {-3.2, 3.2, axis_scale::linear, tick_kind::pi, "<i>φ</i>"};
    p.y = {-1.2, 1.2, axis_scale::linear, tick_kind::automatic, "<i>v</i><sub>0</sub>"};
    line_layer l;
    polyline pl;
    for (int i = 0; i <= 200; ++i) pl.push_back({-3.2 + 6.4 * i / 200, std::sin(-3.2 + 6.4 * i / 200)});
    l.lines.push_back(pl);
    l.legend = "sin <i>φ</i>";
    l.arrows_per_line = 2;
    p.layers.emplace_back(l);
    p.legend = panel::legend_pos::top_left;
    f.panels.push_back(p);
    return f;
}

style test_style() {
    style st;
    st.font_family = "DejaVu Sans";
    return st;
}

std::string render(format fm, double dpi = 72) {
    const figure f = small_figure();
    const style st = test_style();
    return render_to_bytes(fm, {f.width_pt, f.height_pt, dpi, "test"}, [&](cairo_t* cr) { draw_figure(cr, f, st); });
}

}  // namespace

TEST_CASE("surface: each format has its signature") {
    CHECK(render(format::png).substr(1, 3) == "PNG");
    CHECK(render(format::pdf).starts_with("%PDF-"));
    CHECK(render(format::svg).find("<svg") != std::string::npos);
    CHECK(render(format::ps).starts_with("%!PS"));
    CHECK(render(format::eps).find("EPSF") != std::string::npos);
}

TEST_CASE("surface: the same figure gives the same bytes, whatever was drawn before") {
    for (format fm : {format::png, format::pdf, format::svg, format::ps, format::eps}) {
        CAPTURE(std::string(extension(fm)));
        const std::string a = render(fm);
        (void)render(format::svg);  // advances Cairo's process-wide SVG id counters
        const std::string b = render(fm);
        CHECK(a == b);
    }
    const std::string pdf = render(format::pdf);
    CHECK(pdf.find("/CreationDate (20150601000000Z)") != std::string::npos);
    const std::string ps = render(format::ps);
    CHECK(ps.find("%%CreationDate: (20150601000000)") != std::string::npos);
}

TEST_CASE("surface: SVG ids are renumbered in order of appearance") {
    const std::string in = R"x(<g id="surface57"><use xlink:href="#glyph12-3"/><use xlink:href="#glyph12-9"/><g clip-path="url(#clip8)">)x";
    CHECK(renumber_svg_ids(in) == R"x(<g id="surface0"><use xlink:href="#glyph0-3"/><use xlink:href="#glyph0-9"/><g clip-path="url(#clip0)">)x");
}

TEST_CASE("surface: vector files stay vector") {
    CHECK(render(format::svg).find("<image") == std::string::npos);
    CHECK(render(format::pdf).find("/Subtype /Image") == std::string::npos);
}

TEST_CASE("surface: the PDF (poppler) and the SVG (librsvg) rasterise like the PNG") {
    // Mean absolute difference per channel over the image, 0-255 scale. Antialiasing of
    // the three rasterisers differs at edges only; a misplaced element moves it far more.
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "kyvadlo-formats-test";
    fs::create_directories(dir);
    auto write = [&](const std::string& name, const std::string& bytes) {
        std::ofstream(dir / name, std::ios::binary) << bytes;
    };
    write("f.png", render(format::png, 144));
    write("f.pdf", render(format::pdf));
    write("f.svg", render(format::svg));
    const std::string d = dir.string();
    REQUIRE(std::system(("pdftoppm -r 144 -png -singlefile " + d + "/f.pdf " + d + "/from-pdf").c_str()) == 0);
    REQUIRE(std::system(("rsvg-convert -d 144 -p 144 " + d + "/f.svg -o " + d + "/from-svg.png").c_str()) == 0);
    auto load = [](const std::string& path) { return cairo_image_surface_create_from_png(path.c_str()); };
    cairo_surface_t* ref = load(d + "/f.png");
    for (const std::string other : {"/from-pdf.png", "/from-svg.png"}) {
        CAPTURE(other);
        cairo_surface_t* s = load(d + other);
        REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
        REQUIRE(cairo_image_surface_get_width(s) == cairo_image_surface_get_width(ref));
        REQUIRE(cairo_image_surface_get_height(s) == cairo_image_surface_get_height(ref));
        const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
        const unsigned char* a = cairo_image_surface_get_data(ref);
        const unsigned char* b = cairo_image_surface_get_data(s);
        const int sa = cairo_image_surface_get_stride(ref), sb = cairo_image_surface_get_stride(s);
        // Rasterisers antialias edges differently (poppler most), so pixels are compared as
        // 8x8 block means: edge noise averages out, a moved or missing element does not.
        double worst_block = 0, sum = 0;
        for (int by = 0; by + 8 <= h; by += 8)
            for (int bx = 0; bx + 8 <= w; bx += 8)
                for (int c = 0; c < 3; ++c) {
                    double da = 0, db = 0;
                    for (int y = by; y < by + 8; ++y)
                        for (int x = bx; x < bx + 8; ++x) {
                            da += a[y * sa + 4 * x + c];
                            db += b[y * sb + 4 * x + c];
                            sum += std::abs(int(a[y * sa + 4 * x + c]) - int(b[y * sb + 4 * x + c]));
                        }
                    worst_block = std::max(worst_block, std::fabs(da - db) / 64.0);
                }
        const double mean = sum / (3.0 * w * h);
        MESSAGE(other, ": mean absolute difference ", mean, " levels, worst 8x8 block ", worst_block, " levels");
        // Measured: poppler 4.4 mean / 41 worst block (its glyph rasterising moves edges by up
        // to a pixel), librsvg 0.9 / 12. A label moved by 5 pt exceeds 100 in its blocks.
        const bool poppler = other == "/from-pdf.png";
        CHECK(worst_block < (poppler ? 64.0 : 24.0));
        CHECK(mean < (poppler ? 6.0 : 2.0));
        cairo_surface_destroy(s);
    }
    cairo_surface_destroy(ref);
    fs::remove_all(dir);
}
