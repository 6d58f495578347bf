// The colour and dash a curve takes by its series index, with the styles as a scene resolves
// them: every one of a panel's first P × D curves differs from the others (palette of P colours,
// D dash patterns), and while the plain cycle keeps them apart it is the plain cycle.
#include "english_scene.hpp"
#include "render/series_cycle.hpp"
#include "render/style.hpp"
#include "scene/build_figure.hpp"
#include "scene/scene.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <numeric>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

using namespace kyvadlo;

namespace {

// A palette of `p` distinct greys, as a scene writes it.
std::string palette_of(int p) {
    std::string s = "palette = [";
    for (int i = 0; i < p; ++i) s += fmt::format("{}\"#{:02x}{:02x}{:02x}\"", i ? ", " : "", 10 * i, 10 * i, 10 * i);
    return s + "]\n";
}

render::style style_of(const std::string& overrides) {
    return test::parse_english("[scene]\nstyle = \"thesis\"\n[style]\n" + overrides +
                                   "[model]\nkind = \"simple\"\n[[panel]]\nkind = \"phase-portrait\"\n",
                               "cycle.toml")
        .style;
}

using look = std::tuple<double, double, double, std::vector<double>>;
look look_of(const render::style& st, int n) {
    const render::color c = render::series_color(st, n);
    return {c.r, c.g, c.b, render::series_dash(st, n)};
}

void check_cycle(const render::style& st) {
    const std::size_t p = st.palette.size(), d = st.dashes.size();
    CAPTURE(p);
    CAPTURE(d);
    std::set<look> seen;
    for (int n = 0; n < int(p * d); ++n) {
        CAPTURE(n);
        CHECK(seen.insert(look_of(st, n)).second);  // differs from every earlier curve
        if (std::size_t(n) < std::lcm(p, d)) {
            CHECK(look_of(st, n) == look{st.palette[std::size_t(n) % p].r, st.palette[std::size_t(n) % p].g,
                                         st.palette[std::size_t(n) % p].b, st.dashes[std::size_t(n) % d]});
        }
    }
    // After P × D curves the pairs come round again, in the same order.
    for (int n = 0; n < int(p * d); ++n) CHECK(look_of(st, n + int(p * d)) == look_of(st, n));
}

}  // namespace

TEST_CASE("series cycle: with the thesis style's dashes, the first P x D curves differ for P = 1, 2, 3, 8") {
    for (int p : {1, 2, 3, 8}) {
        const render::style st = style_of(palette_of(p));
        REQUIRE(st.palette.size() == std::size_t(p));
        REQUIRE(st.dashes.size() == 6);
        check_cycle(st);
    }
}

TEST_CASE("series cycle: with dashes given explicitly, the first P x D curves differ for P = 1, 2, 3, 8") {
    for (int p : {1, 2, 3, 8})
        for (const std::string dashes : {"dashes = [[], [4, 2], [1, 2], [5, 2, 1, 2]]\n", "dashes = [[], [4, 2]]\n",
                                         "dashes = [[], [4, 2], [1, 2]]\n"}) {
            const render::style st = style_of(palette_of(p) + dashes);
            REQUIRE(st.palette.size() == std::size_t(p));
            check_cycle(st);
        }
}

TEST_CASE("series cycle: every (colour, dash) pair once in P x D series, for every P and D up to 12") {
    for (std::size_t p = 1; p <= 12; ++p)
        for (std::size_t d = 1; d <= 12; ++d) {
            std::set<std::pair<std::size_t, std::size_t>> pairs;
            for (int n = 0; n < int(p * d); ++n) {
                const auto s = render::series_slot_of(p, d, n);
                REQUIRE(s.color < p);
                REQUIRE(s.dash < d);
                pairs.insert({s.color, s.dash});
            }
            CHECK(pairs.size() == p * d);
        }
}

TEST_CASE("series cycle: five trajectories with a black palette take five dash patterns") {
    const auto sc = test::parse_english(
        "[scene]\nstyle = \"thesis\"\n[style]\npalette = [\"#000000\"]\n[model]\nkind = \"simple\"\n"
        "[[panel]]\nkind = \"phase-portrait\"\ncurves = \"trajectories\"\nduration = 1\n"
        "starts = [[0.3, 0], [0.6, 0], [0.9, 0], [1.2, 0], [1.5, 0]]\n",
        "black.toml");
    const auto fig = scene::build_figure(sc);
    std::set<std::vector<double>> dashes;
    for (const auto& l : fig.panels[0].layers)
        if (const auto* line = std::get_if<render::line_layer>(&l.content)) dashes.insert(render::series_dash(sc.style, line->s.series));
    CHECK(dashes.size() == 5);
}
