// The chaos panels' axes without x or y given: what each panel draws, in its units.
#include "core/error.hpp"
#include "english_scene.hpp"
#include "scene/build_figure.hpp"
#include "scene/scene.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

using namespace kyvadlo;

TEST_CASE("chaos axes: a Poincare section defaults to (gamma, gamma') within the energy's reach") {
    const auto sc = test::parse_english("[model]\nkind = \"double\"\n[[panel]]\nkind = \"poincare\"\nenergy = -15\n", "p.toml");
    const auto& p = sc.panels.at(0);
    CHECK(p.x.label == "<i>γ</i>");
    CHECK(p.x.min == doctest::Approx(-std::numbers::pi));
    CHECK(p.x.max == doctest::Approx(std::numbers::pi));
    CHECK(p.x.ticks == render::tick_kind::pi);
    CHECK(p.y.label == "<i>γ̇</i> [rad/s]");
    // Unit masses and arms, g = 9.8: T = E - V(0, 0) = -15 + 29.4 J, all of it in gamma' at
    // phi' = 0 and gamma = phi: gamma'^2 = 2 T (m1 + m2) / (m1 m2 l2^2).
    CHECK(p.y.max == doctest::Approx(1.05 * std::sqrt(2 * 14.4 * 2)));
    CHECK(p.y.min == doctest::Approx(-p.y.max));
    CHECK_THROWS_WITH_AS(test::parse_english("[model]\nkind = \"double\"\n[[panel]]\nkind = \"poincare\"\nenergy = -30\n", "p.toml"),
                         doctest::Contains("p.toml:5:10: [[panel]] 1: energy: -30 J is at or below the least energy"), usage_error);
}

TEST_CASE("chaos axes: the Lyapunov panels default to their own quantities, the exponents' range fitted") {
    const auto conv = test::parse_english("[model]\nkind = \"double\"\n[[panel]]\nkind = \"lyapunov-convergence\"\nduration = \"20s\"\n", "c.toml");
    CHECK(conv.panels[0].x.label == "<i>t</i> [s]");
    CHECK(conv.panels[0].x.max == doctest::Approx(20));
    const auto fig = scene::build_figure(conv);
    // Every running estimate of the exponent lies inside the fitted y range.
    const auto& out = fig.panels.at(0);
    int points = 0;
    for (const auto& layer : out.layers)
        if (const auto* l = std::get_if<render::line_layer>(&layer.content))
            for (const auto& pl : l->lines)
                for (const auto& q : pl) {
                    CHECK(q.y >= out.y.min);
                    CHECK(q.y <= out.y.max);
                    ++points;
                }
    CHECK(points > 50);
    const auto en = test::parse_english("[model]\nkind = \"double\"\n[[panel]]\nkind = \"lyapunov-energy\"\nenergies = [-20, 40]\ncount = 3\nduration = \"5s\"\n", "e.toml");
    CHECK(en.panels[0].x.label == "<i>E</i> [J]");
    CHECK(en.panels[0].x.min == doctest::Approx(-20));
    CHECK(en.panels[0].x.max == doctest::Approx(40));
}
