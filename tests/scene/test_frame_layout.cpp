// An animation frame's layout as plain data: rigs fitted to their motion, readable text, the
// time and the overlay off the panels' content, bobs coloured as their trails, trails that follow
// the motion between frames.
#include "render/draw.hpp"
#include "render/text.hpp"
#include "render/color.hpp"
#include "scene/animate.hpp"
#include "scene/scene.hpp"
#include "sim/exact_simple.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace kyvadlo;

namespace {

namespace fs = std::filesystem;

scene::parse_options options() {
    scene::parse_options po;
    po.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return po;
}

scene::scene parse_text(const std::string& name, const std::string& text) {
    const fs::path file = fs::temp_directory_path() / ("kyvadlo-layout-" + name + ".toml");
    std::ofstream(file) << text;
    auto sc = scene::parse_scene_file(file.string(), options());
    fs::remove(file);
    return sc;
}

// A single pendulum from [phi0, v0] on a 1280×720 frame, 30 fps, 2 s, in the dark style.
scene::scene swing(const std::string& start, const std::string& extra = "") {
    return parse_text("swing", "[scene]\nstyle = \"dark\"\n[video]\nsize = [1280, 720]\nfps = 30\nduration = \"2s\"\n"
                               "[model]\nkind = \"simple\"\nl = \"1m\"\ng = 9.8\n[[panel]]\nkind = \"pendulum\"\nposition = [0, 0, 0.5, 1]\n"
                               "starts = [" + start + "]\ntrail = \"1s\"\n" + extra);
}

bool intersects(const render::rect& a, const render::rect& b) {
    return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}

// Data to page in a panel's plot (y up in data, down on the page).
render::point to_page(const render::panel& p, const render::rect& plot, render::point q) {
    return {plot.x + (q.x - p.x.min) / (p.x.max - p.x.min) * plot.w, plot.y + (p.y.max - q.y) / (p.y.max - p.y.min) * plot.h};
}

// The page box a text layer takes, as draw_figure places it.
render::rect text_rect(const render::panel& p, const render::rect& plot, const render::text_layer& t, const render::style& st) {
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(s);
    const render::text_box b = render::measure_text(cr, t.markup, {st.font_family, t.size_pt > 0 ? t.size_pt : st.font_size_pt});
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    const render::point q = to_page(p, plot, t.at);
    return {q.x - t.anchor_x * b.width, q.y - t.anchor_y * b.height, b.width, b.height};
}

std::vector<const render::text_layer*> texts(const render::panel& p) {
    std::vector<const render::text_layer*> out;
    for (const auto& l : p.layers)
        if (const auto* t = std::get_if<render::text_layer>(&l.content)) out.push_back(t);
    return out;
}

// Distance from q to the polyline's nearest segment.
double distance(render::point q, const std::vector<render::point>& pl) {
    double best = 1e300;
    for (std::size_t i = 1; i < pl.size(); ++i) {
        const render::point a = pl[i - 1], b = pl[i];
        const double dx = b.x - a.x, dy = b.y - a.y, n2 = dx * dx + dy * dy;
        const double u = n2 > 0 ? std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / n2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(q.x - a.x - u * dx, q.y - a.y - u * dy));
    }
    return best;
}

// A panel's trail: its line layers with more than two points (the rods have two or three), joined.
std::vector<render::point> trail_of(const render::panel& p) {
    std::vector<render::point> out;
    for (const auto& l : p.layers)
        if (const auto* ll = std::get_if<render::line_layer>(&l.content); ll && ll->line && ll->marker == render::marker_kind::none)
            for (const auto& pl : ll->lines)
                if (pl.size() > 1 && !(pl.size() <= 3 && pl.front().x == 0 && pl.front().y == 0))
                    for (const auto& q : pl)
                        if (out.empty() || q.x != out.back().x || q.y != out.back().y) out.push_back(q);
    return out;
}

}  // namespace

TEST_CASE("animation layout: a swing below the pivot fills its panel, a rotation keeps its whole circle") {
    // 30°: the bob stays between y = -1 m and y = -cos 30° m, so nothing above the pivot is kept.
    const auto below = scene::describe_frame(swing("[\"30deg\", 0]"), 10);
    const auto& p = below.figure.panels.at(0);
    const render::rect plot = render::lay_out_figure(below.figure, below.style).plots.at(0);
    const double s = plot.h / (p.y.max - p.y.min);  // pt per metre
    CHECK(plot.w / (p.x.max - p.x.min) == doctest::Approx(s).epsilon(1e-9));  // one scale both ways
    const double x_reach = std::sin(30 * M_PI / 180);
    // The motion's box, pivot included (0.5 m × 1 m), is the larger part of the plot's height ...
    CHECK(1.0 * s > 0.7 * plot.h);
    // ... and the pivot stays in, with less than a tenth of the height above it.
    CHECK(p.y.max > 0);
    CHECK(p.y.max * s < 0.1 * plot.h);
    CHECK(p.x.min < -x_reach);
    CHECK(p.x.max > x_reach);
    CHECK(p.y.min < -1);
    // Before, the rig kept 1.12 times its reach all round: a quarter of the scale this has.
    CHECK(s > 1.6 * plot.h / (2 * 1.12));

    // 8 rad/s from the bottom: over the top (v² > 4 g/l), the whole circle of radius 1 m.
    const auto over = scene::describe_frame(swing("[0, 8]"), 10);
    const auto& q = over.figure.panels.at(0);
    CHECK(q.x.min < -1);
    CHECK(q.x.max > 1);
    CHECK(q.y.min < -1);
    CHECK(q.y.max > 1);
    const render::rect plot2 = render::lay_out_figure(over.figure, over.style).plots.at(0);
    const double s2 = plot2.h / (q.y.max - q.y.min);
    CHECK(std::max(2 * s2 / plot2.w, 2 * s2 / plot2.h) > 0.75);  // and fills the panel one way
    // The same scale in every frame.
    const auto later = scene::describe_frame(swing("[0, 8]"), 50);
    CHECK(later.figure.panels.at(0).x.min == q.x.min);
    CHECK(later.figure.panels.at(0).y.max == q.y.max);
}

TEST_CASE("animation layout: every text of a teaching scene's frame is at least 2.5 % of the frame's height") {
    for (const char* name : {"01-large-amplitude", "02-linear-vs-nonlinear", "03-damped", "04-double-trails", "05-chaos-fan",
                             "06-phase-flow", "07-period-error", "08-normal-modes", "09-route-to-chaos"})
        for (const int h : {720, 1080}) {
            CAPTURE(std::string(name));
            CAPTURE(h);
            scene::scene sc = scene::parse_scene_file(std::string(KYVADLO_SOURCE_DIR) + "/scenes/teaching/" + name + ".toml", options());
            sc.video.width = h * 16 / 9;
            sc.video.height = h;
            sc.width_pt = sc.video.width;
            sc.height_pt = sc.video.height;
            sc.video.frames = 3;
            const auto d = scene::describe_frame(sc, 2);
            const double least = 0.025 * h;  // pt: a frame's point is a pixel
            CHECK(d.style.tick_font_size_pt >= least);
            CHECK(d.style.font_size_pt >= least);
            CHECK(d.style.title_font_size_pt >= least);
            for (const auto& p : d.figure.panels)
                for (const auto* t : texts(p)) CHECK((t->size_pt > 0 ? t->size_pt : d.style.font_size_pt) >= least);
            // The time is drawn in a strip of its own, off every panel's plot.
            const auto layout = render::lay_out_figure(d.figure, d.style);
            const auto& strip = d.figure.panels.back();
            REQUIRE(texts(strip).size() == 1);
            CHECK(texts(strip)[0]->markup.starts_with("<i>t</i> ="));
            const render::rect time_box = text_rect(strip, layout.plots.back(), *texts(strip)[0], d.style);
            for (std::size_t i = 0; i + 1 < d.figure.panels.size(); ++i) CHECK_FALSE(intersects(time_box, layout.plots[i]));
        }
    // A style that asks for 4 %.
    auto sc = swing("[\"30deg\", 0]", "[style]\nvideo_text_height = 0.04\n");
    const auto d = scene::describe_frame(sc, 0);
    CHECK(d.style.tick_font_size_pt >= 0.04 * 720 - 1e-9);
    CHECK(d.style.tick_font_size_pt <= 0.04 * 720 + 1e-9);  // the smallest exactly there
}

TEST_CASE("animation layout: the overlay lies off the motion's box") {
    // 160°: x from -1 to 1 m, y from -1 m to -cos 160° m; the overlay below it (the panel is
    // narrow) and the box of the motion on the page must not meet.
    for (const char* start : {"[\"160deg\", 0]", "[\"20deg\", 0]"}) {
        CAPTURE(std::string(start));
        const auto d = scene::describe_frame(swing(start), 20);
        const auto& p = d.figure.panels.at(0);
        const render::rect plot = render::lay_out_figure(d.figure, d.style).plots.at(0);
        const double a = std::atof(start + 2) * M_PI / 180;
        const double xr = std::sin(std::min(a, M_PI / 2)), ytop = -std::cos(a);
        const render::point lo = to_page(p, plot, {-xr, -1}), hi = to_page(p, plot, {xr, ytop});
        const render::rect motion{lo.x, hi.y, hi.x - lo.x, lo.y - hi.y};
        const auto overlay = texts(p);
        REQUIRE(overlay.size() == 2);
        for (const auto* t : overlay) {
            const render::rect r = text_rect(p, plot, *t, d.style);
            CHECK_FALSE(intersects(r, motion));
            // Inside the plot, which clips it.
            CHECK(r.x >= plot.x);
            CHECK(r.y + r.h <= plot.y + plot.h + 1e-9);
        }
    }
}

TEST_CASE("animation layout: each bob has its trail's colour, a double pendulum's two bobs two colours, bob_colors sets them") {
    const auto colours = [](const render::panel& p) {
        std::vector<render::color> trails, bobs;
        for (const auto& l : p.layers)
            if (const auto* ll = std::get_if<render::line_layer>(&l.content)) {
                if (!ll->s.c) continue;
                if (ll->marker == render::marker_kind::circle) bobs.push_back(*ll->s.c);
                else if (ll->line && ll->s.c->a < 1) {
                    render::color c = *ll->s.c;
                    c.a = 1;  // a trail fades by alpha
                    if (trails.empty() || trails.back().r != c.r || trails.back().g != c.g || trails.back().b != c.b) trails.push_back(c);
                }
            }
        return std::pair{trails, bobs};
    };
    const auto same = [](const render::color& a, const render::color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; };
    scene::scene sc = scene::parse_scene_file(std::string(KYVADLO_SOURCE_DIR) + "/scenes/teaching/04-double-trails.toml", options());
    sc.video.frames = 100;  // past the title card's still (2 s), with a trail behind the bobs
    const auto [trails, bobs] = colours(scene::describe_frame(sc, 90).figure.panels.at(0));
    REQUIRE(trails.size() == 2);  // upper, lower
    REQUIRE(bobs.size() == 2);
    CHECK(same(bobs[0], trails[0]));
    CHECK(same(bobs[1], trails[1]));
    CHECK_FALSE(same(bobs[0], bobs[1]));

    const auto custom = parse_text("bobs", "[video]\nduration = \"1s\"\n[model]\nkind = \"double\"\n[[panel]]\nkind = \"double-pendulum\"\n"
                                           "starts = [[\"120deg\", 0, \"120deg\", 0]]\nbob_colors = [\"#ff0000\", \"#00ff00\"]\n");
    const auto [t2, b2] = colours(scene::describe_frame(custom, 20).figure.panels.at(0));
    REQUIRE(b2.size() == 2);
    REQUIRE(t2.size() == 2);
    CHECK(same(b2[0], {1, 0, 0, 1}));
    CHECK(same(b2[1], {0, 1, 0, 1}));
    // A trail takes its bob's colour, darkened as far as its newest part needs to stand 3:1
    // against the background: #00ff00 on white needs it, #ff0000 does not.
    const render::color bg = custom.style.background;
    CHECK(same(t2[0], b2[0]));
    CHECK_FALSE(same(t2[1], b2[1]));
    CHECK(same(t2[1], render::with_contrast(b2[1], bg, 0.85, 3)));
    for (const auto& t : t2) {
        const render::color shown{bg.r + 0.85 * (t.r - bg.r), bg.g + 0.85 * (t.g - bg.g), bg.b + 0.85 * (t.b - bg.b), 1};
        CHECK(render::contrast_ratio(shown, bg) >= 3);
    }
    const scene::scene dark = swing("[\"60deg\", 0]", "bob_colors = [\"#123456\"]\n");
    const auto single = colours(scene::describe_frame(dark, 20).figure.panels.at(0));
    REQUIRE(single.second.size() == 1);
    CHECK(same(single.first.at(0), render::with_contrast(single.second[0], dark.style.background, 0.85, 3)));
    CHECK(same(single.second[0], {0x12 / 255.0, 0x34 / 255.0, 0x56 / 255.0, 1}));
}

TEST_CASE("animation layout: a trail stays within a pixel of the exact motion between frames") {
    // 160° at 30 fps: the bob passes the bottom at 6.2 m/s, 0.2 m a frame; a chord between
    // frames would miss the arc by more than a pixel.
    const auto d = scene::describe_frame(swing("[\"160deg\", 0]"), 45);
    const auto& p = d.figure.panels.at(0);
    const render::rect plot = render::lay_out_figure(d.figure, d.style).plots.at(0);
    std::vector<render::point> trail;
    for (const auto& q : trail_of(p)) trail.push_back(to_page(p, plot, q));
    REQUIRE(trail.size() > 31);
    const sim::simple_exact exact(9.8, 160 * M_PI / 180, 0);
    std::vector<render::point> frames_only;
    double worst = 0, worst_frames_only = 0;
    for (int k = 15; k <= 45; ++k) {
        const auto x = exact.at(k / 30.0);
        frames_only.push_back(to_page(p, plot, {std::sin(x[0]), -std::cos(x[0])}));
    }
    for (int i = 0; i <= 30 * 50; ++i) {
        const double t = 0.5 + i / (30.0 * 50);
        const auto x = exact.at(t);
        const render::point q = to_page(p, plot, {std::sin(x[0]), -std::cos(x[0])});
        worst = std::max(worst, distance(q, trail));
        worst_frames_only = std::max(worst_frames_only, distance(q, frames_only));
    }
    MESSAGE("largest distance from the exact motion: ", worst, " px (chords between frames alone: ", worst_frames_only, " px)");
    CHECK(worst < 1.0);
    CHECK(worst_frames_only > 1.0);  // so that the test would see chords
}

TEST_CASE("animation layout: every teaching scene's overlays read at half of 1080p, and [video] overlay chooses them") {
    // The time and each pendulum panel's parameters and energy: digits at least 13 px high when
    // a 1080p frame is seen at half its size (overlay_text_height 0.025 of the frame's height).
    namespace fs = std::filesystem;
    int scenes = 0;
    for (const auto& e : fs::directory_iterator(std::string(KYVADLO_SOURCE_DIR) + "/scenes/teaching")) {
        CAPTURE(e.path().string());
        scene::parse_options o = options();
        o.sets = {"video.size=[1920,1080]"};
        const scene::scene sc = scene::parse_scene_file(e.path().string(), o);
        const auto d = scene::describe_frame(sc, sc.video.frames - 1);
        int overlays = 0;
        for (const auto& p : d.figure.panels)
            for (const auto* t : texts(p)) {
                if (t->markup.find("<i>t</i> = ") == std::string::npos && t->markup.find("1/s²") == std::string::npos &&
                    t->markup.find(" J") == std::string::npos && t->markup.find(" m") == std::string::npos)
                    continue;
                CAPTURE(t->markup);
                CHECK(render::digit_height(d.style.font_family, t->size_pt) / 2 >= 13);
                ++overlays;
            }
        CHECK(overlays >= 1);
        ++scenes;
    }
    CHECK(scenes == 9);

    // Only what overlay lists: no time strip, only the energy on the pendulum.
    const auto only = parse_text("only", "[video]\nsize = [1280, 720]\nduration = \"1s\"\noverlay = [\"energy\"]\n[[panel]]\nkind = \"pendulum\"\n"
                                         "starts = [[\"60deg\", 0]]\n");
    const auto d = scene::describe_frame(only, 10);
    std::vector<std::string> shown;
    for (const auto& p : d.figure.panels)
        for (const auto* t : texts(p)) shown.push_back(t->markup);
    REQUIRE(shown.size() == 1);
    CHECK(shown[0].find("<i>H</i> = ") == 0);
    CHECK(shown[0].find("(nelineární)") != std::string::npos);  // whose energy, in the scene's language
}
