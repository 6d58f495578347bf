// Styled curves, legends, annotations and panel letters, checked on the built figures (plain
// data, before drawing): what a scene asks for is what the layers hold.
#include "core/error.hpp"
#include "english_scene.hpp"
#include "scene/build_figure.hpp"
#include "scene/panel_letters.hpp"
#include "scene/panels/phase_portrait.hpp"
#include "scene/scene.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace kyvadlo;

namespace {

scene::scene parse(const std::string& text) { return test::parse_english(text, "styles.toml"); }

std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const usage_error& e) {
        return e.what();
    }
    return "";
}

template <class L>
std::vector<const L*> layers_of(const render::panel& p) {
    std::vector<const L*> out;
    for (const auto& l : p.layers)
        if (const auto* x = std::get_if<L>(&l.content)) out.push_back(x);
    return out;
}

const std::string portrait = "[model]\nkind = \"simple\"\n[[panel]]\nkind = \"phase-portrait\"\ncurves = \"trajectories\"\nduration = 1\n";

}  // namespace

TEST_CASE("styles: trajectories from starts take the style's series by index, each its own layer") {
    const auto sc = parse(portrait + "starts = [[0.5, 0], [1.0, 0], [1.5, 0]]\n");
    const auto fig = scene::build_figure(sc);
    const auto lines = layers_of<render::line_layer>(fig.panels[0]);
    REQUIRE(lines.size() == 3);
    for (int k = 0; k < 3; ++k) {
        CHECK(lines[std::size_t(k)]->s.series == k);
        CHECK(!lines[std::size_t(k)]->s.c);        // the palette's colour k at draw time
        CHECK(!lines[std::size_t(k)]->s.dash_pt);  // the dash cycle's pattern k
        CHECK(lines[std::size_t(k)]->lines.size() == 1);
        CHECK(lines[std::size_t(k)]->legend.empty());
    }
    // Each layer is its own start's trajectory: it starts there.
    CHECK(lines[1]->lines[0].front().x == doctest::Approx(1.0));
}

TEST_CASE("styles: [[panel.trajectory]] sets start, duration, label, colour, dash and width; the label is a legend entry") {
    const auto sc = parse(portrait + "starts = [[0.5, 0]]\nlegend = \"top-right\"\n"
                          "[[panel.trajectory]]\nstart = [\"60deg\", 0]\nduration = \"0.5s\"\nlabel = \"<i>A</i>\"\ncolor = \"#ff000080\"\n"
                          "dash = [3, 1]\nwidth = \"2pt\"\n");
    const auto fig = scene::build_figure(sc);
    const auto lines = layers_of<render::line_layer>(fig.panels[0]);
    REQUIRE(lines.size() == 2);
    const auto& t = *lines[1];
    CHECK(t.s.series == 1);
    CHECK(t.legend == "<i>A</i>");
    REQUIRE(t.s.c);
    CHECK(t.s.c->r == doctest::Approx(1.0));
    CHECK(t.s.c->a == doctest::Approx(128.0 / 255.0));
    REQUIRE(t.s.dash_pt);
    CHECK(*t.s.dash_pt == std::vector<double>{3, 1});
    CHECK(*t.s.width_pt == doctest::Approx(2.0));
    CHECK(t.lines[0].front().x == doctest::Approx(std::numbers::pi / 3));
    CHECK(sc.panels[0].options<scene::panels::phase_portrait_options>().durations == std::vector<double>{1.0, 0.5});
    CHECK(scene::detail::has_legend_entry(fig.panels[0]));
    CHECK(fig.warnings.empty());
}

TEST_CASE("styles: a legend without a labelled curve is a warning naming where legend is set") {
    const auto fig = scene::build_figure(parse(portrait + "starts = [[0.5, 0]]\nlegend = \"top-right\"\n"));
    REQUIRE(fig.warnings.size() == 1);
    CHECK(fig.warnings[0].starts_with("styles.toml:8:10: legend:"));
}

TEST_CASE("styles: each approximation has the same stroke and marker in period-curves and period-errors") {
    const std::string names = "approximations = [\"T0\", \"bernoulli\", \"lima-arun\", \"kidd-fogg\", \"agm-2\", \"log-asymptote\"]\nmarkers = true\n";
    const auto sc = parse("[model]\nkind = \"simple\"\n[[panel]]\nkind = \"period-curves\"\nposition = [0, 0, 0.5, 1]\n" + names +
                          "[[panel]]\nkind = \"period-errors\"\nposition = [0.5, 0, 0.5, 1]\napproximations = [\"log-asymptote\", \"agm-2\", "
                          "\"kidd-fogg\", \"lima-arun\", \"bernoulli\", \"T0\"]\nmarkers = true\n");
    const auto fig = scene::build_figure(sc);
    const auto curves = layers_of<render::line_layer>(fig.panels[0]);
    const auto errors = layers_of<render::line_layer>(fig.panels[1]);
    REQUIRE(curves.size() == 7);  // the exact T first
    REQUIRE(errors.size() == 6);
    CHECK(curves[0]->legend == "<i>T</i>");
    std::vector<std::pair<std::optional<render::color>, std::optional<std::vector<double>>>> seen;
    for (std::size_t k = 1; k < curves.size(); ++k) {
        const auto& c = *curves[k];
        INFO(c.legend);
        const render::line_layer* e = nullptr;
        for (const auto* x : errors)
            if (x->legend == c.legend) e = x;
        REQUIRE(e);
        REQUIRE(c.s.c);
        REQUIRE(e->s.c);
        CHECK(c.s.c->r == e->s.c->r);
        CHECK(c.s.c->g == e->s.c->g);
        CHECK(c.s.c->b == e->s.c->b);
        CHECK(c.s.dash_pt == e->s.dash_pt);
        CHECK(c.s.width_pt == e->s.width_pt);
        CHECK(c.marker == e->marker);
        // Never the exact period's solid line, and no two approximations alike.
        REQUIRE(c.s.dash_pt);
        CHECK(!c.s.dash_pt->empty());
        for (const auto& [col, dash] : seen) CHECK_FALSE((col->r == c.s.c->r && col->g == c.s.c->g && col->b == c.s.c->b && dash == c.s.dash_pt));
        seen.emplace_back(c.s.c, c.s.dash_pt);
    }
}

TEST_CASE("styles: annotations become text, arrow and span layers in the axes' units, bands under the curves") {
    const auto sc = parse(portrait + "starts = [[0.5, 0]]\nx = { range = [\"-pi\", \"pi\"] }\ny = { range = [-8, 8] }\n"
                          "[[panel.annotation]]\nkind = \"text\"\nat = [\"30deg\", \"2rad/s\"]\ntext = \"a\"\nanchor = \"bottom-left\"\ncolor = \"blue\"\n"
                          "[[panel.annotation]]\nkind = \"arrow\"\nfrom = [0, 7]\nto = [\"90deg\", 4]\ntext = \"b\"\n"
                          "[[panel.annotation]]\nkind = \"line\"\ny = 6.26\ntext = \"c\"\nlabel = \"sep\"\ndash = \"dotted\"\n"
                          "[[panel.annotation]]\nkind = \"band\"\nx = [\"-30deg\", \"30deg\"]\ncolor = \"#00000020\"\ntext = \"d\"\n");
    const auto fig = scene::build_figure(sc);
    CHECK(fig.warnings.empty());
    const auto& p = fig.panels[0];
    REQUIRE(p.layers.size() == 5);
    // The band first, under the trajectory.
    const auto* band = std::get_if<render::span_layer>(&p.layers[0].content);
    REQUIRE(band);
    CHECK(band->vertical);
    CHECK(band->lo == doctest::Approx(-std::numbers::pi / 6));
    CHECK(band->hi == doctest::Approx(std::numbers::pi / 6));
    CHECK(band->fill.a == doctest::Approx(32.0 / 255.0));
    CHECK(band->markup == "d");
    CHECK(std::holds_alternative<render::line_layer>(p.layers[1].content));
    const auto* text = std::get_if<render::text_layer>(&p.layers[2].content);
    REQUIRE(text);
    CHECK(text->at.x == doctest::Approx(std::numbers::pi / 6));
    CHECK(text->at.y == doctest::Approx(2.0));
    CHECK(text->anchor_x == 0.0);
    CHECK(text->anchor_y == 1.0);
    CHECK(text->c);
    const auto* arrow = std::get_if<render::arrow_layer>(&p.layers[3].content);
    REQUIRE(arrow);
    CHECK(arrow->from.y == doctest::Approx(7.0));
    CHECK(arrow->to.x == doctest::Approx(std::numbers::pi / 2));
    CHECK(arrow->markup == "b");
    CHECK(!arrow->anchor);
    const auto* line = std::get_if<render::span_layer>(&p.layers[4].content);
    REQUIRE(line);
    CHECK(!line->vertical);
    CHECK(line->lo == line->hi);
    CHECK(line->lo == doctest::Approx(6.26));
    CHECK(line->legend == "sep");
    CHECK(*line->s.dash_pt == std::vector<double>{1.2, 1.8});
    CHECK(scene::detail::has_legend_entry(p));
}

TEST_CASE("styles: annotations outside the axes are warnings with their place") {
    const auto fig = scene::build_figure(parse(portrait + "starts = [[0.5, 0]]\ny = { range = [-8, 8] }\n"
                                               "[[panel.annotation]]\nkind = \"text\"\nat = [0, 9]\ntext = \"a\"\n"
                                               "[[panel.annotation]]\nkind = \"line\"\nx = 10\n"));
    REQUIRE(fig.warnings.size() == 2);
    CHECK(fig.warnings[0].starts_with("styles.toml:10:8: annotation: at (0, 9) lies outside the axes"));
    CHECK(fig.warnings[1].starts_with("styles.toml:14:8: annotation: the line at x = 10 lies outside the axis"));
}

TEST_CASE("styles: bad annotations and trajectories name file:line:column, the key and what is allowed") {
    const std::string a = portrait + "starts = [[0.5, 0]]\n[[panel.annotation]]\n";
    CHECK(error_of(a + "kind = \"text\"\ntext = \"a\"\n").starts_with("styles.toml:8:1: [[panel]] 1, [[panel.annotation]] 1: at: a text annotation needs at = [x, y]"));
    CHECK(error_of(a + "kind = \"text\"\ntext = \"a\"\nat = [0, 0]\nanchor = \"middle\"\n")
              .starts_with("styles.toml:12:10: [[panel]] 1, [[panel.annotation]] 1: anchor: 'middle' is not an anchor; allowed: top-left"));
    CHECK(error_of(a + "kind = \"band\"\nx = [1, 0]\n").starts_with("styles.toml:10:5: [[panel]] 1, [[panel.annotation]] 1: x: expected [a, b] with a < b"));
    CHECK(error_of(a + "kind = \"band\"\nx = [0, 1]\ny = [0, 1]\n").find("a band needs either x = [a, b] or y = [a, b]") != std::string::npos);
    CHECK(error_of(a + "kind = \"arrow\"\nfrom = [0, 0]\n").starts_with("styles.toml:8:1: [[panel]] 1, [[panel.annotation]] 1: to: an arrow needs"));
    CHECK(error_of(a + "kind = \"text\"\ntext = \"a\"\nat = [0, 0]\ndash = \"dashed\"\n")
              .starts_with("styles.toml:12:8: [[panel]] 1, [[panel.annotation]] 1: dash: not a key of a text annotation"));
    CHECK(error_of(a + "kind = \"circle\"\n").find("kind: ") != std::string::npos);
    CHECK(error_of(portrait + "[[panel.trajectory]]\nlabel = \"a\"\n").starts_with("styles.toml:7:1: [[panel]] 1, [[panel.trajectory]] 1: start:"));
    CHECK(error_of("[model]\nkind = \"simple\"\n[[panel]]\nkind = \"phase-portrait\"\n[[panel.trajectory]]\nstart = [0, 1]\n")
              .find("needs curves = \"trajectories\"") != std::string::npos);
    CHECK(error_of("[scene]\npanel_letters = true\n[video]\nduration = 1\n[[panel]]\nkind = \"pendulum\"\nstarts = [[0.5, 0]]\n")
              .starts_with("styles.toml:2:17: [scene]: panel_letters:"));
}

TEST_CASE("styles: panel letters run in reading order, by top and then left") {
    // 2 x 2, listed column by column.
    CHECK(scene::panel_letters({{0, 0, 0.5, 0.5}, {0, 0.5, 0.5, 0.5}, {0.5, 0, 0.5, 0.5}, {0.5, 0.5, 0.5, 0.5}}) ==
          std::vector<std::string>{"(a)", "(c)", "(b)", "(d)"});
    // A tall panel on the left, two stacked on the right; tops equal up to rounding are one row.
    CHECK(scene::panel_letters({{0.5, 0.5, 0.5, 0.5}, {0, 0, 0.5, 1}, {0.5, 1e-9, 0.5, 0.5}}) ==
          std::vector<std::string>{"(c)", "(a)", "(b)"});
    std::vector<std::array<double, 4>> many(28, {0, 0, 1, 1});
    for (std::size_t k = 0; k < many.size(); ++k) many[k][1] = 0.01 * double(k);
    const auto l = scene::panel_letters(many);
    CHECK(l[25] == "(z)");
    CHECK(l[26] == "(aa)");
    // In the figure: the letters reach the panels.
    const auto fig = scene::build_figure(parse("[scene]\npanel_letters = true\n[model]\nkind = \"simple\"\n"
                                               "[[panel]]\nkind = \"rig-simple\"\nposition = [0.5, 0, 0.5, 1]\n"
                                               "[[panel]]\nkind = \"rig-simple\"\nposition = [0, 0, 0.5, 1]\n"));
    CHECK(fig.panels[0].letter == "(b)");
    CHECK(fig.panels[1].letter == "(a)");
    CHECK(scene::build_figure(parse("[model]\nkind = \"simple\"\n[[panel]]\nkind = \"rig-simple\"\n")).panels[0].letter.empty());
}

TEST_CASE("styles: a closed orbit is drawn once around, a rotation for its whole duration") {
    const auto sc = parse("[model]\nkind = \"simple\"\n[[panel]]\nkind = \"phase-portrait\"\ncurves = \"trajectories\"\nduration = 10\n"
                          "starts = [[\"90deg\", 0], [0, 7]]\n");
    const auto fig = scene::build_figure(sc);
    const auto lines = layers_of<render::line_layer>(fig.panels[0]);
    REQUIRE(lines.size() == 2);
    // One period (2.369 s at 90 deg, l = 1 m, g = 9.8) ends where it began: back at rest at 90 deg,
    // having passed the other turning point once.
    const auto& lib = lines[0]->lines[0];
    CHECK(lib.back().x == doctest::Approx(std::numbers::pi / 2).epsilon(1e-6));
    CHECK(lib.back().y == doctest::Approx(0).scale(1).epsilon(1e-5));
    int turns = 0;
    for (std::size_t i = 1; i + 1 < lib.size(); ++i) turns += (lib[i].y > 0) != (lib[i + 1].y > 0);
    CHECK(turns == 1);
    // v0 = 7 > 2 w: over the top, still going after 10 s (phi well past a few turns).
    CHECK(lines[1]->lines[0].back().x > 6 * std::numbers::pi);
}

TEST_CASE("styles: in an animation frame the annotations join the still layers, bands first") {
    // A frame as an animation panel describes it: one still layer, then one that moves.
    const auto sc = parse("[video]\nsize = [320, 240]\nduration = \"1s\"\n[model]\nkind = \"simple\"\n[[panel]]\nkind = \"phase-point\"\n"
                          "starts = [[1, 0]]\n[[panel.annotation]]\nkind = \"line\"\nx = 0\n[[panel.annotation]]\nkind = \"band\"\ny = [-1, 1]\n");
    REQUIRE(sc.panels[0].annotations.size() == 2);
    render::panel out;
    render::line_layer still, moving;
    still.legend = "still";
    moving.legend = "moving";
    out.layers = {render::layer{still}, render::layer{moving, true}};
    render::figure fig;
    scene::panels::add_annotations(sc.panels[0], out, fig);
    REQUIRE(out.layers.size() == 4);
    CHECK(!out.layers[0].moving);
    CHECK(!out.layers[1].moving);
    CHECK(!out.layers[2].moving);
    CHECK(out.layers[3].moving);
    const auto* band = std::get_if<render::span_layer>(&out.layers[0].content);
    REQUIRE(band);
    CHECK(band->hi > band->lo);
    CHECK(std::get<render::line_layer>(out.layers[1].content).legend == "still");
    const auto* line = std::get_if<render::span_layer>(&out.layers[2].content);
    REQUIRE(line);
    CHECK(line->vertical);
    CHECK(std::get<render::line_layer>(out.layers[3].content).legend == "moving");
}

TEST_CASE("styles: lyapunov-convergence styles each method's curve by its own table") {
    const auto fig = scene::build_figure(parse("[model]\nkind = \"double\"\n[[panel]]\nkind = \"lyapunov-convergence\"\nduration = \"1s\"\n"
                                               "x = { range = [0, 1] }\ny = { range = [0, 4] }\nlegend = \"top-right\"\n"
                                               "two_trajectories = { label = \"pair\", color = \"red\", dash = \"dotted\" }\n"));
    const auto lines = layers_of<render::line_layer>(fig.panels[0]);
    REQUIRE(lines.size() == 2);
    CHECK(lines[0]->legend == "variational equations");
    CHECK(lines[0]->s.series == 0);
    CHECK(!lines[0]->s.c);
    CHECK(lines[1]->legend == "pair");
    REQUIRE(lines[1]->s.c);
    CHECK(lines[1]->s.c->r == doctest::Approx(0.75));
    CHECK(*lines[1]->s.dash_pt == std::vector<double>{1.2, 1.8});
}
