// Units on axes: the style's brackets in every kind's default labels, units a data column
// carries, computed curves beside a data panel's files, and level curves that would double the
// separatrix left out.
#include "english_scene.hpp"
#include "core/error.hpp"
#include "scene/build_figure.hpp"
#include "scene/panels/common.hpp"
#include "scene/unit_label.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <variant>

using namespace kyvadlo;

namespace {
scene::scene parsed(const std::string& text, const std::string& lang = "en") {
    scene::parse_options o;
    o.lang = lang;
    o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return scene::parse_scene_text(text, test::example_path("units"), o);
}

std::string error_of(const std::string& text) {
    try {
        (void)parsed(text);
    } catch (const usage_error& e) {
        return e.what();
    }
    return "";
}

const std::string series = "[[panel]]\nkind = \"time-series\"\n[[panel.curve]]\nstart = [\"30deg\", 0]\n";
}  // namespace

TEST_CASE("unit_label: the style's brackets") {
    render::style st;
    CHECK(scene::unit_label("<i>t</i>", "s", st) == "<i>t</i> [s]");
    CHECK(scene::unit_label("<i>t</i>", "", st) == "<i>t</i>");
    st.brackets = render::unit_brackets::round;
    CHECK(scene::unit_label("amplitude", "rad", st) == "amplitude (rad)");
}

TEST_CASE("unit_brackets: every default label with a unit, in either language; a given label kept") {
    const auto sc = parsed(series);
    CHECK(sc.panels[0].x.label == "time <i>t</i> [s]");
    CHECK(sc.panels[0].y.label == "<i>φ</i> [rad]");
    const auto cs = parsed(series, "cs");
    CHECK(cs.panels[0].x.label == "čas <i>t</i> [s]");
    const auto round = parsed("[style]\nunit_brackets = \"round\"\n" + series);
    CHECK(round.panels[0].x.label == "time <i>t</i> (s)");
    CHECK(round.panels[0].y.label == "<i>φ</i> (rad)");
    const auto spectrum = parsed("[style]\nunit_brackets = \"round\"\n[[panel]]\nkind = \"spectrum\"\nstarts = [[\"90deg\", 0]]\n");
    CHECK(spectrum.panels[0].x.label == "<i>f</i> (Hz)");
    CHECK(spectrum.panels[0].y.label == "amplitude (rad)");
    const auto given = parsed("[style]\nunit_brackets = \"round\"\n" + series + "[panel.x]\nlabel = \"<i>t</i> [s]\"\n");
    CHECK(given.panels[0].x.label == "<i>t</i> [s]");
    CHECK(error_of("[style]\nunit_brackets = \"curly\"\n" + series).find("unit_brackets: 'curly'") != std::string::npos);
}

TEST_CASE("data: a column's unit from x_unit or its header; values in SI; ranges and annotations in units") {
    // data/damped-120deg.csv: t in s, phi in rad; read as ms, every time is 1/1000 of it.
    const auto sc = parsed("[[panel]]\nkind = \"data\"\nx = { range = [\"0s\", \"0.02s\"] }\n[[panel.curve]]\nfile = \"data/damped-120deg.csv\"\n"
                           "x = \"t\"\ny = \"phi\"\nx_unit = \"ms\"\n[[panel.annotation]]\nkind = \"text\"\ntext = \"a\"\nat = [\"10ms\", \"90deg\"]\n");
    CHECK(sc.panels[0].x.max == doctest::Approx(0.02).epsilon(1e-15));
    CHECK(sc.panels[0].x.label == "t [s]");
    CHECK(sc.panels[0].y.label == "phi [rad]");
    const auto fig = scene::build_figure(sc);
    const auto& l = std::get<render::line_layer>(fig.panels[0].layers[0].content);
    // The file's second row: t = 0.01 (read as 0.01 ms).
    CHECK(l.lines[0][1].x == doctest::Approx(1e-5).epsilon(1e-12));
    // A unitless column: the message names it and says how to give it a unit.
    const std::string e = error_of("[[panel]]\nkind = \"data\"\nx = { range = [\"0s\", \"2s\"] }\n[[panel.curve]]\n"
                                   "file = \"data/work-precision-simple.csv\"\nx = \"rhs_evals\"\ny = \"error\"\n");
    CHECK(e.find("x: range: '0s' is not a plain number: the x column 'rhs_evals' has no unit; give it one with x_unit = \"s\"") !=
          std::string::npos);
    CHECK(error_of("[[panel]]\nkind = \"data\"\n[[panel.curve]]\nfile = \"data/simple-120deg.csv\"\nx = \"t\"\ny = \"phi\"\nx_unit = \"furlong\"\n")
              .find("x_unit: 'furlong' is not a unit; allowed: s, ms, min, rad, deg") != std::string::npos);
    // Curves of one axis share its unit.
    CHECK(error_of("[[panel]]\nkind = \"data\"\n[[panel.curve]]\nfile = \"data/simple-120deg.csv\"\nx = \"t\"\ny = \"phi\"\n"
                   "[[panel.curve]]\nfile = \"data/simple-120deg.csv\"\nx = \"t\"\ny = \"energy\"\n")
              .find("the y of this curve ('energy') is unitless and curve 1's ('phi') in rad") != std::string::npos);
}

TEST_CASE("data: a computed curve beside a file's, over the file's times") {
    const auto sc = parsed("[[panel]]\nkind = \"data\"\n[[panel.curve]]\nfile = \"data/damped-120deg-cz.csv\"\ndelimiter = \";\"\n"
                           "decimal = \",\"\nx = \"t\"\ny = \"phi\"\nmarker = \"circle\"\nline = false\n"
                           "[[panel.curve]]\nquantity = \"phi\"\nstart = [\"120deg\", 0]\nmodel = { kind = \"damped\", c = \"0.3/s\" }\n");
    const auto fig = scene::build_figure(sc);
    REQUIRE(fig.panels[0].layers.size() == 2);
    const auto& exact = std::get<render::line_layer>(fig.panels[0].layers[1].content).lines[0];
    CHECK(exact.front().x == 0);
    CHECK(exact.front().y == doctest::Approx(2 * std::numbers::pi / 3).epsilon(1e-12));
    CHECK(exact.back().x == doctest::Approx(10).epsilon(1e-12));  // the file's last time
    // The file's points (rounded to 4 decimals) lie on it: its value at t = 0.25 s.
    const auto& points = std::get<render::line_layer>(fig.panels[0].layers[0].content).lines[0];
    CHECK(points[1].x == 0.25);
    std::size_t i = 1;
    while (exact[i].x < 0.25) ++i;
    const double f = (0.25 - exact[i - 1].x) / (exact[i].x - exact[i - 1].x);
    const double at = exact[i - 1].y + f * (exact[i].y - exact[i - 1].y);
    CHECK(std::fabs(at - points[1].y) < 1e-4);  // the file's 4 decimals, and the samples' spacing
    CHECK(error_of("[[panel]]\nkind = \"data\"\n[[panel.curve]]\nfile = \"data/simple-120deg.csv\"\nx = \"t\"\ny = \"phi\"\nstart = [1, 0]\n")
              .find("a curve is either a file's columns") != std::string::npos);
    CHECK(error_of("[[panel]]\nkind = \"data\"\n[[panel.curve]]\nfile = \"data/simple-120deg.csv\"\nx = \"t\"\ny = \"phi\"\nmethod = \"rk4\"\n")
              .find("method: a key of a computed curve, which needs start") != std::string::npos);
}

TEST_CASE("level curves beside the separatrix: left out within the gap, to first order") {
    // ω = 1, 10 pt per unit both ways (k = 1): the gap at φ = 0 is |√(2(h + 1)) − 2| × 10 pt.
    const auto h_at = [](double dv) { return (2 + dv) * (2 + dv) / 2 - 1; };
    CHECK(scene::panels::hugs_separatrix(1.0, 1, 10, 10, 2));
    CHECK(scene::panels::hugs_separatrix(h_at(0.19), 1, 10, 10, 2));
    CHECK_FALSE(scene::panels::hugs_separatrix(h_at(0.21), 1, 10, 10, 2));
    CHECK(scene::panels::hugs_separatrix(h_at(-0.19), 1, 10, 10, 2));
    CHECK_FALSE(scene::panels::hugs_separatrix(-2, 1, 10, 10, 2));  // below the well: no curve
    // k = 4 (40 pt a rad/s): the least gap across is 2k/(1 + k²) = 8/17 of the gap at φ = 0.
    CHECK(scene::panels::hugs_separatrix(h_at(0.105), 1, 10, 40, 2));   // 4.2 pt × 8/17 = 1.98
    CHECK_FALSE(scene::panels::hugs_separatrix(h_at(0.107), 1, 10, 40, 2));  // 4.28 × 8/17 = 2.01
    // A phase portrait with the separatrix leaves out the level at its energy (9.8 1/s²).
    const auto sc = parsed("[[panel]]\nkind = \"phase-portrait\"\nlevels = [-5, 9.8, 9.81, 20]\nseparatrix = true\n");
    const auto fig = scene::build_figure(sc);
    const auto& c = std::get<render::contour_layer>(fig.panels[0].layers[0].content);
    CHECK(c.levels == std::vector<double>{-5, 20});
}
