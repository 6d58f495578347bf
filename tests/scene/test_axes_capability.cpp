// The axes as a capability: every kind in the registry that has x and y axes takes `legend` and
// [[panel.annotation]] without code of its own, and draws each kind of annotation (text, arrow,
// line, band) in its figure or its animation's frames.
#include "english_scene.hpp"
#include "scene/animate.hpp"
#include "scene/build_figure.hpp"
#include "scene/keys.hpp"
#include "scene/panels/panel_unit.hpp"
#include "scene/scene.hpp"

#include <doctest/doctest.h>

#include <fmt/format.h>

#include <set>
#include <string>
#include <cmath>
#include <variant>
#include <vector>

using namespace kyvadlo;

namespace {

scene::scene parsed(const std::string& text, const scene::panel_unit& u) { return test::parse_english(text, test::example_path(u.decl.name)); }

// The example with one annotation of each kind inside its first panel's axes, appended after
// the panel's own tables (so that they belong to the first [[panel]], the examples' only one
// where they have more). Bare numbers are in the axes' SI units.
// The value a fraction f along an axis.
double along(const render::axis& a, double f) {
    return a.scale == render::axis_scale::log ? a.min * std::pow(a.max / a.min, f) : a.min + (a.max - a.min) * f;
}

// `p` is the first panel as drawn: its axes are those the kind fitted (a data panel's to its data).
std::string annotated(const std::string& example, const render::panel& p) {
    const auto at = [&](double fx, double fy) { return fmt::format("[{:.17g}, {:.17g}]", along(p.x, fx), along(p.y, fy)); };
    std::string s = example;
    s += fmt::format("\n[[panel.annotation]]\nkind = \"text\"\ntext = \"note\"\nat = {}\n", at(0.3, 0.7));
    s += fmt::format("\n[[panel.annotation]]\nkind = \"arrow\"\nfrom = {}\nto = {}\ntext = \"here\"\n", at(0.6, 0.8), at(0.5, 0.5));
    s += fmt::format("\n[[panel.annotation]]\nkind = \"line\"\ny = {:.17g}\nlabel = \"reference\"\n", along(p.y, 0.4));
    s += fmt::format("\n[[panel.annotation]]\nkind = \"band\"\nx = [{:.17g}, {:.17g}]\ntext = \"band\"\n", along(p.x, 0.2), along(p.x, 0.35));
    return s;
}

render::panel drawn_panel(const scene::scene& sc) {
    if (sc.animation) return scene::describe_frame(sc, 0).figure.panels.at(0);
    return scene::build_figure(sc).panels.at(0);
}

int count_of(const std::vector<render::layer>& layers, std::size_t index) {
    int n = 0;
    for (const auto& l : layers) n += l.content.index() == index;
    return n;
}

// The first panel's layers as drawn: a figure's, or an animation's first frame's (where the
// annotations are drawn with the still background).
std::vector<render::layer> layers_of(const scene::scene& sc) {
    if (sc.animation) return scene::describe_frame(sc, 0).figure.panels.at(0).layers;
    return scene::build_figure(sc).panels.at(0).layers;
}

std::string picture(const scene::scene& sc) {
    if (sc.animation) return scene::render_animation_frames(sc, {0}, 1.0).at(0);
    return test::figure_svg(sc);
}

}  // namespace

TEST_CASE("axes capability: every kind with axes takes legend and [[panel.annotation]] and draws each annotation") {
    int kinds = 0;
    std::set<std::string> with_axes;
    for (const auto* u : scene::panel_units()) {
        INFO(u->decl.name);
        // The capability's keys are declared for exactly the kinds with axes.
        CHECK((scene::find_key(u->decl.keys, "annotation") != nullptr) == u->axes);
        CHECK((scene::find_key(u->decl.keys, "legend") != nullptr) == u->axes);
        if (!u->axes) continue;
        with_axes.insert(u->decl.name);
        const scene::scene plain = parsed(u->decl.example, *u);
        const std::string text = annotated(u->decl.example, drawn_panel(plain));
        INFO(text);
        const scene::scene marked = parsed(text, *u);
        const auto& p = marked.panels.at(0);
        REQUIRE(p.annotations.size() == 4);
        if (!marked.animation) {
            for (const auto& w : scene::build_figure(marked).warnings) CHECK_MESSAGE(w.find("annotation:") == std::string::npos, w);
        }

        const auto before = layers_of(plain), after = layers_of(marked);
        CHECK(after.size() == before.size() + 4);
        const render::layer_content text_l = render::text_layer{}, arrow_l = render::arrow_layer{}, span_l = render::span_layer{};
        CHECK(count_of(after, text_l.index()) == count_of(before, text_l.index()) + 1);
        CHECK(count_of(after, arrow_l.index()) == count_of(before, arrow_l.index()) + 1);
        CHECK(count_of(after, span_l.index()) == count_of(before, span_l.index()) + 2);  // the line and the band
        CHECK(picture(plain) != picture(marked));
        ++kinds;
    }
    // The kinds whose figures have axes, time-series, data and spectrum among them.
    for (const char* k : {"phase-portrait", "time-series", "data", "spectrum", "poincare", "flip-map", "phase-point", "period-trace"}) {
        INFO(k);
        CHECK(with_axes.count(k) == 1);
    }
    CHECK(kinds >= 13);
}

TEST_CASE("axes capability: legend takes every placement on a kind that had no legend of its own") {
    for (const char* place : {"top-left", "top-right", "bottom-left", "bottom-right", "outside-right"}) {
        INFO(place);
        const std::string text = fmt::format(
            "[model]\nkind = \"double\"\n\n[[panel]]\nkind = \"poincare\"\nenergy = -15\ncount = 2\nduration = \"5s\"\nlegend = \"{}\"\n\n"
            "[[panel.annotation]]\nkind = \"line\"\ny = 0\nlabel = \"γ̇ = 0\"\n",
            place);
        const auto sc = test::parse_english(text, "legend.toml");
        CHECK(sc.panels.at(0).legend != render::panel::legend_pos::none);
        const auto fig = scene::build_figure(sc);
        CHECK(fig.panels.at(0).legend == sc.panels.at(0).legend);
        CHECK(fig.warnings.empty());  // the line's label is an entry
    }
}

// The example with its first panel's x axis given ticks = { values = [...] } (and minor ticks on
// a linear axis) at three places inside the range it draws, in place of its own ticks.
std::string with_tick_values(const std::string& example, const render::panel& p, std::vector<double>& values) {
    values = {along(p.x, 0.2), along(p.x, 0.5), along(p.x, 0.8)};
    const std::string ticks = fmt::format("ticks = {{ values = [{:.17g}, {:.17g}, {:.17g}]{} }}", values[0], values[1], values[2],
                                          p.x.scale == render::axis_scale::linear ? ", minor = 1" : "");
    std::string s = example;
    const std::size_t x = s.find("\nx = { ");
    if (x == std::string::npos) {
        const std::size_t kind = s.find("\n", s.find("kind = "));
        return s.insert(kind + 1, "x = { " + ticks + " }\n");
    }
    const std::size_t end = s.find('\n', x + 1);
    std::string line = s.substr(x + 1, end - x - 1);
    for (const std::string own : {"ticks = \"pi\", ", ", ticks = \"pi\"", "ticks = \"degrees\", ", ", ticks = \"degrees\""})
        if (const std::size_t at = line.find(own); at != std::string::npos) line.erase(at, own.size());
    line.insert(std::string("x = { ").size(), ticks + ", ");
    return s.replace(x + 1, end - x - 1, line);
}

TEST_CASE("axes capability: every kind with axes takes ticks = { values, minor } on its axes and draws them there") {
    int kinds = 0;
    for (const auto* u : scene::panel_units()) {
        if (!u->axes) continue;
        INFO(u->decl.name);
        // Declared once, in the axes' keys: the same sub-keys on x and y of every kind.
        for (const char* axis : {"x", "y"}) {
            const auto* a = scene::find_key(u->decl.keys, axis);
            REQUIRE(a != nullptr);
            const auto* t = scene::find_key(a->keys, "ticks");
            REQUIRE(t != nullptr);
            for (const char* k : {"step", "values", "minor", "labels"}) CHECK(scene::find_key(t->keys, k) != nullptr);
        }
        const auto plain = parsed(u->decl.example, *u);
        std::vector<double> values;
        const std::string text = with_tick_values(u->decl.example, drawn_panel(plain), values);
        INFO(text);
        const auto sc = parsed(text, *u);
        const render::panel p = drawn_panel(sc);
        REQUIRE(p.x.rule.values.size() == 3);
        for (int i = 0; i < 3; ++i) CHECK(p.x.rule.values[std::size_t(i)] == doctest::Approx(values[std::size_t(i)]).epsilon(1e-12));
        CHECK(!picture(sc).empty());
        ++kinds;
    }
    CHECK(kinds >= 10);
}
