// The time-series panel's curves against independently written references, its errors at the
// curve's key, and the data panel's reading of a CSV.
#include "core/error.hpp"
#include "english_scene.hpp"
#include "scene/build_figure.hpp"
#include "scene/panels/curve_panel.hpp"
#include "scene/scene.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

using namespace kyvadlo;

namespace {

scene::scene parse(const std::string& text) { return test::parse_english(text, "series.toml"); }
// Parsed as if it lay in scenes/examples/, beside its data files.
const std::string beside_data = std::string(KYVADLO_SOURCE_DIR) + "/scenes/examples/data-test.toml";

const render::polyline& curve(const render::figure& f, std::size_t k) {
    return std::get<render::line_layer>(f.panels.at(0).layers.at(k).content).lines.at(0);
}

std::string error_of(const std::string& text) {
    try {
        (void)parse(text);
    } catch (const usage_error& e) {
        return e.what();
    }
    return "";
}

// The largest of a curve's finite values with t in [t0, t1].
double max_between(const render::polyline& pl, double t0, double t1) {
    double m = 0;
    for (const auto& p : pl)
        if (p.x >= t0 && p.x <= t1 && std::isfinite(p.y)) m = std::max(m, p.y);
    return m;
}

}  // namespace

TEST_CASE("time-series: the linear model's phi(t) is phi0 cos(w t)") {
    const auto sc = parse(R"([model]
kind = "linear"
l = "0.5m"
g = 9.81
[[panel]]
kind = "time-series"
x = { range = ["0s", "10s"] }
[[panel.curve]]
quantity = "phi"
start = ["0.3rad", 0]
[[panel.curve]]
quantity = "dphi"
start = ["0.3rad", 0]
)");
    const auto fig = scene::build_figure(sc);
    const double w = std::sqrt(9.81 / 0.5);
    const auto& phi = curve(fig, 0);
    const auto& dphi = curve(fig, 1);
    REQUIRE(phi.size() >= 1000);  // finer than the panel's pixels at 300 dpi
    CHECK(phi.front().x == 0.0);
    CHECK(phi.back().x == 10.0);
    double worst = 0, worst_rate = 0;
    for (std::size_t i = 0; i < phi.size(); ++i) {
        worst = std::max(worst, std::fabs(phi[i].y - 0.3 * std::cos(w * phi[i].x)));
        worst_rate = std::max(worst_rate, std::fabs(dphi[i].y + 0.3 * w * std::sin(w * dphi[i].x)));
    }
    // The closed form in double precision: a few ulps of 0.3, growing with w t up to 44 rad.
    CHECK(worst < 1e-12);
    CHECK(worst_rate < 1e-11);
    // The y range is fitted to the curves: the rate's amplitude 0.3 w = 1.329 rad/s, widened to
    // whole steps of 0.5 (about six across).
    CHECK(fig.panels[0].y.min == doctest::Approx(-1.5));
    CHECK(fig.panels[0].y.max == doctest::Approx(1.5));
}

TEST_CASE("time-series: the symplectic method's energy error stays bounded, rk4's grows") {
    // A thousand periods of a 170 deg swing (T = 4.896 s), both at h = 50 ms.
    const auto sc = parse(R"([[panel]]
kind = "time-series"
x = { range = ["0s", "4896s"] }
y = { range = [1e-12, 1], scale = "log" }
[[panel.curve]]
quantity = "energy-error"
start = ["170deg", 0]
method = "symplectic"
step = "50ms"
[[panel.curve]]
quantity = "energy-error"
start = ["170deg", 0]
method = "rk4"
step = "50ms"
)");
    const auto fig = scene::build_figure(sc);
    const auto& sym = curve(fig, 0);
    const auto& rk4 = curve(fig, 1);
    CHECK(std::isnan(sym.front().y));  // 0 at t = 0: a gap on the log axis
    const double sym_early = max_between(sym, 0, 490), sym_late = max_between(sym, 4406, 4896);
    const double rk4_early = max_between(rk4, 0, 490), rk4_late = max_between(rk4, 4406, 4896);
    MESSAGE("symplectic: " << sym_early << " then " << sym_late << "; rk4: " << rk4_early << " then " << rk4_late);
    // Bounded: the last hundred periods' largest error is the first hundred's, within 10 %.
    CHECK(sym_late < 1.1 * sym_early);
    CHECK(sym_late < 1e-6);
    // rk4 loses energy about linearly in time: nine times as much by the last hundred periods.
    CHECK(rk4_late > 5 * rk4_early);
    CHECK(rk4_late > 1e4 * sym_late);
}

TEST_CASE("time-series: curves that do not fit their model are errors at the key") {
    const std::string head = "[[panel]]\nkind = \"time-series\"\n[[panel.curve]]\n";
    CHECK(error_of(head + "quantity = \"gamma\"\nstart = [1, 0]\n").find("series.toml:4:12: [[panel]] 1, [[panel.curve]] 1: quantity: 'gamma' is the lower arm's") == 0);
    CHECK(error_of(head + "quantity = \"energy-error\"\nstart = [1, 0]\nmodel = { kind = \"damped\", c = \"0.3/s\" }\n")
              .find("loses energy by its damping") != std::string::npos);
    CHECK(error_of(head + "start = [1, 0]\nmodel = \"damped\"\n").empty());
    // Without a y range, a log axis (energy-error's default, or asked for) is fitted, not refused.
    CHECK(error_of(head + "quantity = \"energy-error\"\nstart = [1, 0]\n").empty());
    CHECK(error_of("[[panel]]\nkind = \"time-series\"\ny = { scale = \"log\" }\n[[panel.curve]]\nstart = [1, 0]\n").empty());
    CHECK(error_of(head + "start = [1, 0]\nmodel = { kind = \"damped\", c = 0.1 }\nmethod = \"symplectic\"\n")
              .find("series.toml:6:10: [[panel]] 1, [[panel.curve]] 1: method: 'symplectic' does not apply to the curve's damped model") == 0);
    CHECK(error_of(head + "start = [1, 0]\nmethod = \"dopri5\"\nstep = 0.01\n").find("step: a fixed step needs") != std::string::npos);
    CHECK(error_of(head + "start = [1, 0, 0, 0]\n").find("start: expected [phi0, dphi0] for the simple model") != std::string::npos);
    CHECK(error_of(head + "start = [1, 0]\nmodel = \"double\"\n").find("expected [phi0, dphi0, gamma0, dgamma0]") != std::string::npos);
    CHECK(error_of(head + "start = [1.4142135623730951, 0]\nmodel = \"linear\"\nquantity = \"energy-error\"\n").find("E(0) = 0") != std::string::npos);
    CHECK(error_of("[[panel]]\nkind = \"time-series\"\n").find("curve: the panel needs at least one [[panel.curve]]") != std::string::npos);
    CHECK(error_of(head + "start = [1, 0]\nwidth = 100\n").find("width") != std::string::npos);
}

TEST_CASE("time-series: the double pendulum's energy is conserved to its error estimate") {
    const auto sc = parse(R"([model]
kind = "double"
[[panel]]
kind = "time-series"
x = { range = ["0s", "5s"] }
[[panel.curve]]
quantity = "energy"
start = ["90deg", 0, "90deg", 0]
[[panel.curve]]
quantity = "gamma"
start = ["90deg", 0, "90deg", 0]
)");
    const auto fig = scene::build_figure(sc);
    const auto& e = curve(fig, 0);
    // From rest at 90 deg both: E = V = -(m1 + m2) g l1 cos(phi) - m2 g l2 cos(gamma) = 0 J.
    for (const auto& p : e) CHECK(std::fabs(p.y) < 1e-7);
    CHECK(curve(fig, 1).front().y == doctest::Approx(1.5707963267948966));
}

TEST_CASE("data: a CSV of kyvadlo simulate read into points, a log axis fitted to whole decades") {
    // Parsed as if it lay in scenes/examples/, beside data/simple-120deg.csv (561 rows, t in [0, 2.8] s).
    const auto sc = test::parse_english(R"([[panel]]
kind = "data"
y = { scale = "log" }
[[panel.curve]]
file = "data/simple-120deg.csv"
x = "t"
y = "energy"
)", beside_data);
    REQUIRE(sc.panels.at(0).options<scene::panels::curve_panel_options>().curves.size() == 1);
    const auto& pts = sc.panels[0].options<scene::panels::curve_panel_options>().curves[0].points;
    REQUIRE(pts.size() == 561);
    CHECK(pts.front().x == 0.0);
    CHECK(pts.back().x == doctest::Approx(2.8).epsilon(1e-15));
    // H = v^2/2 - w^2 cos(phi) = -9.8 cos(120 deg) = 4.9 1/s^2 all along the closed form.
    for (const auto& p : pts) CHECK(p.y == doctest::Approx(4.9).epsilon(1e-12));
    const auto fig = scene::build_figure(sc);
    CHECK(fig.panels[0].x.min == 0.0);
    CHECK(fig.panels[0].x.max == doctest::Approx(3.0));  // steps of 0.5
    CHECK(fig.panels[0].y.min == doctest::Approx(1.0));  // the decade holding 4.9
    CHECK(fig.panels[0].y.max == doctest::Approx(10.0));
    CHECK(fig.panels[0].x.label == "t [s]");  // simulate's t is in seconds
    CHECK(fig.panels[0].y.label == "energy");
}

TEST_CASE("data: where keeps a tidy file's rows by exact text; markers and a legend panel reach the figure") {
    // scenes/examples/data/work-precision-simple.csv: 32 rows of two cases and three methods.
    const auto sc = test::parse_english(R"([[panel]]
kind = "data"
position = [0, 0, 0.7, 1]
[[panel.curve]]
file = "data/work-precision-simple.csv"
where = { case = "simple 90 deg", method = "dop853" }
x = "error"
y = "rhs_evals"
marker = "square"
line = false
[[panel]]
kind = "legend"
position = [0.7, 0, 0.3, 1]
[[panel.entry]]
label = "dop853"
marker = "square"
line = false
)", beside_data);
    const auto& pts = sc.panels.at(0).options<scene::panels::curve_panel_options>().curves.at(0).points;
    // The file's five dop853 rows of that case, in its order (tol 1e-4 ... 1e-12).
    REQUIRE(pts.size() == 5);
    const double error[] = {2.056e-03, 8.593e-06, 7.257e-08, 9.130e-11, 1.632e-12}, evals[] = {989, 1977, 3218, 5203, 7993};
    for (std::size_t i = 0; i < 5; ++i) {
        CHECK(pts[i].x == error[i]);
        CHECK(pts[i].y == evals[i]);
    }
    const auto fig = scene::build_figure(sc);
    const auto& l = std::get<render::line_layer>(fig.panels.at(0).layers.at(0).content);
    CHECK(l.marker == render::marker_kind::square);
    CHECK(!l.line);
    const auto& key = fig.panels.at(1);
    CHECK(!key.frame);
    CHECK(key.legend == render::panel::legend_pos::top_left);
    REQUIRE(key.layers.size() == 1);
    const auto& entry = std::get<render::line_layer>(key.layers[0].content);
    CHECK(entry.legend == "dop853");
    CHECK(entry.marker == render::marker_kind::square);
    CHECK(!entry.line);
    CHECK(entry.lines.empty());
    // A case spelled otherwise keeps no row: exact text, case kept.
    CHECK_THROWS_WITH_AS(test::parse_english(R"([[panel]]
kind = "data"
[[panel.curve]]
file = "data/work-precision-simple.csv"
where = { case = "Simple 90 deg" }
x = "error"
y = "rhs_evals"
)", beside_data),
                         doctest::Contains("data-test.toml:5:9: [[panel]] 1, [[panel.curve]] 1: where: data/work-precision-simple.csv: no row has case = \"Simple 90 deg\""),
                         usage_error);
}
