// The spectrum panel built from scenes: its stems stand at the harmonics of each start, the
// linear model's line at w / 2 pi, and the FFT models' curve peaks at the damped frequency.
#include "scene/build_figure.hpp"
#include "english_scene.hpp"
#include "scene/panels/spectrum.hpp"
#include "scene/scene.hpp"
#include "sim/spectrum.hpp"
#include "sim/spectrum_peaks.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <variant>

using namespace kyvadlo;

namespace {
scene::scene parse(const std::string& text) { return test::parse_english(text, "spectrum.toml"); }
std::vector<render::line_layer> lines_of(const render::panel& p) {
    std::vector<render::line_layer> out;
    for (const auto& l : p.layers)
        if (const auto* ll = std::get_if<render::line_layer>(&l.content)) out.push_back(*ll);
    return out;
}
constexpr double pi = std::numbers::pi;
}  // namespace

TEST_CASE("spectrum panel: stems at the odd harmonics of the exact period, the linear line at w/2pi") {
    const auto sc = parse("[model]\nkind = \"simple\"\nl = 1\ng = 9.8\n[[panel]]\nkind = \"spectrum\"\n"
                          "starts = [[\"120deg\", 0]]\nx = { range = [0, 3] }\n");
    REQUIRE(sc.panels.size() == 1);
    CHECK(sc.panels[0].unit->decl.name == "spectrum");
    CHECK(sc.panels[0].y.scale == render::axis_scale::log);
    const auto fig = scene::build_figure(sc);
    const auto ls = lines_of(fig.panels[0]);
    REQUIRE(ls.size() == 3);  // the linear line, the stems, their tops
    CHECK(ls[0].lines.size() == 1);
    CHECK(ls[0].lines[0][0].x == doctest::Approx(std::sqrt(9.8) / (2 * pi)).epsilon(1e-15));
    CHECK(ls[0].lines[0][1].y == doctest::Approx(120 * pi / 180).epsilon(1e-15));
    const double T = sim::simple_period(9.8, 120 * pi / 180, 0);
    const auto& stems = ls[1].lines;
    // Harmonics 1, 3, 5, ... up to 3 Hz, all above 1e-8 rad at 120 deg.
    REQUIRE(int(stems.size()) == int(std::floor(3 * T + 1) / 2));
    for (std::size_t j = 0; j < stems.size(); ++j) {
        CHECK(stems[j][0].x == doctest::Approx((2 * double(j) + 1) / T).epsilon(1e-14));
        CHECK(stems[j][0].y == 1e-8);  // from the axis's foot
    }
    CHECK(ls[2].legend == "<i>φ</i><sub>0</sub> = 120°");
    CHECK(!ls[2].line);
}

TEST_CASE("spectrum panel: the damped model's FFT peaks at the damped frequency, and is noted") {
    const auto sc = parse("[model]\nkind = \"linear-damped\"\nl = 1\ng = 9.8\nc = 0.2\n[[panel]]\nkind = \"spectrum\"\n"
                          "starts = [[0.1, 0]]\nduration = 100\nlinear = false\nx = { range = [0, 1] }\n");
    const auto fig = scene::build_figure(sc);
    const auto ls = lines_of(fig.panels[0]);
    REQUIRE(ls.size() == 1);
    const auto& pl = ls[0].lines[0];
    std::size_t top = 0;
    for (std::size_t k = 0; k < pl.size(); ++k)
        if (pl[k].y > pl[top].y) top = k;
    // phi'' + c phi' + w^2 phi = 0 rings at sqrt(w^2 - c^2/4) / 2 pi; the bins are 1/100 Hz apart.
    CHECK(std::fabs(pl[top].x - std::sqrt(9.8 - 0.01) / (2 * pi)) <= 0.01);
    CHECK(pl[1].x - pl[0].x == doctest::Approx(0.01));
    REQUIRE(fig.notes.size() == 1);
    CHECK(fig.notes[0].find("resolution 0.01 Hz") != std::string::npos);
}

TEST_CASE("spectrum panel: the double model has no single linear line") {
    CHECK_THROWS_WITH_AS(parse("[model]\nkind = \"double\"\n[[panel]]\nkind = \"spectrum\"\nstarts = [[1, 0, 0, 0]]\nlinear = true\n"),
                         doctest::Contains("two normal modes"), usage_error);
    const auto sc = parse("[model]\nkind = \"double\"\n[[panel]]\nkind = \"spectrum\"\nstarts = [[1, 0, 0.5, 0]]\nduration = 20\n");
    CHECK(!sc.panels[0].options<scene::panels::spectrum_options>().linear_line);
    CHECK(lines_of(scene::build_figure(sc).panels[0]).size() == 1);
}

TEST_CASE("spectrum panel: its numbers are kyvadlo spectrum's, the nome series' and the FFT's bins") {
    // With the panel's default axes and duration the command analyses the same samples: its
    // lines are the panel's stems, and each FFT peak's bin value is the panel's curve there.
    const auto exact = scene::build_figure(parse("[model]\nkind = \"simple\"\n[[panel]]\nkind = \"spectrum\"\n"
                                                 "starts = [[\"170deg\", 0]]\nlinear = false\n"));
    const auto tops = lines_of(exact.panels[0])[1].lines[0];
    const auto lines = sim::simple_harmonics(9.8, 170 * pi / 180, 0, 2 * int(tops.size()) - 1);
    REQUIRE(tops.size() >= 5);
    for (std::size_t j = 0; j < tops.size(); ++j) {
        CHECK(tops[j].x == lines[j].hz);
        CHECK(tops[j].y == lines[j].amplitude);
    }
    const auto sc = parse("[model]\nkind = \"damped\"\nc = 0.05\n[[panel]]\nkind = \"spectrum\"\nstarts = [[\"90deg\", 0]]\nlinear = false\n");
    const auto curve = lines_of(scene::build_figure(sc).panels[0])[0].lines[0];
    const double D = sim::spectrum_default_duration(sc.model);
    const auto f = sim::fft_spectrum_of(sc.model, {90 * pi / 180, 0, 0, 0}, D, sim::fft_sample_count(D, sim::spectrum_default_top_hz(sc.model)),
                                        1e-10, 3);
    REQUIRE(!f.peaks.empty());
    for (const auto& p : f.peaks) {
        const std::size_t k = std::size_t(std::lround(p.bin_hz * D));
        REQUIRE(k < curve.size());  // the curve starts at bin 0 (x from 0 Hz)
        CHECK(curve[k].x == p.bin_hz);
        CHECK(curve[k].y == p.bin_amplitude);
    }
}
