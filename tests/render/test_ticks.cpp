#include "render/ticks.hpp"

#include <doctest/doctest.h>

#include <numbers>

using namespace kyvadlo::render;

TEST_CASE("ticks: multiples of pi with true minus signs") {
    const double pi = std::numbers::pi;
    const auto t = make_ticks(axis{-3 * pi, 3 * pi, axis_scale::linear, tick_kind::pi, ""});
    std::vector<std::string> labels;
    for (const auto& x : t) labels.push_back(x.label);
    CHECK(labels == std::vector<std::string>{"\u22123π", "\u22122π", "\u2212π", "0", "π", "2π", "3π"});
    const auto half = make_ticks(axis{-pi, pi, axis_scale::linear, tick_kind::pi, ""}, 8);
    labels.clear();
    for (const auto& x : half) labels.push_back(x.label);
    CHECK(labels.front() == "\u2212π");
    CHECK(std::find(labels.begin(), labels.end(), "π/2") != labels.end());
    CHECK(std::find(labels.begin(), labels.end(), "\u22123π/4") != labels.end());
    // Fewer ticks wanted (a narrow panel): steps of pi/2 instead of pi/4.
    labels.clear();
    for (const auto& x : make_ticks(axis{-pi, pi, axis_scale::linear, tick_kind::pi, ""}, 4)) labels.push_back(x.label);
    CHECK(labels == std::vector<std::string>{"\u2212π", "\u2212π/2", "0", "π/2", "π"});
    CHECK(pi_label(3, 2) == "3π/2");
    CHECK(pi_label(-2, 2) == "\u2212π");
}

TEST_CASE("ticks: nice numbers, degrees and decades") {
    const auto t = make_ticks(axis{-0.16, 0.02, axis_scale::linear, tick_kind::automatic, ""});
    REQUIRE(!t.empty());
    CHECK(t.front().label == "\u22120.15");
    CHECK(t.back().label == "0");
    CHECK(format_tick_number(-0.0, 2) == "0");
    CHECK(format_tick_number(2.5, 1) == "2.5");
    const auto d = make_ticks(axis{0, std::numbers::pi / 2, axis_scale::linear, tick_kind::degrees, ""});
    CHECK(d.front().label == "0°");
    CHECK(d.back().label == "90°");
    const auto l = make_ticks(axis{1e-12, 10, axis_scale::log, tick_kind::automatic, ""});
    int labelled = 0;
    for (const auto& x : l) labelled += x.label.empty() ? 0 : 1;
    CHECK(labelled >= 5);
    CHECK(labelled <= 9);
    CHECK(l.front().label == "10<sup>\u221212</sup>");
}

TEST_CASE("ticks: the decimal comma, and numbers written into figures") {
    const auto t = make_ticks(axis{-1.5, 1.5, axis_scale::linear, tick_kind::automatic, ""}, 6, ',');
    REQUIRE(!t.empty());
    CHECK(t.front().label == "\u22121,5");
    CHECK(format_tick_number(2.25, 2, ',') == "2,25");
    CHECK(format_tick_number(-0.001, 2, ',') == "0");
    CHECK(figure_number("-1.25", ',') == "\u22121,25");
    CHECK(figure_number("2.5e-03", ',') == "2,5e\u221203");
    CHECK(figure_number("<i>t</i> = 3.50 s", '.') == "<i>t</i> = 3.50 s");
    CHECK(figure_number("<i>t</i> = 3.50 s", ',') == "<i>t</i> = 3,50 s");
    CHECK(figure_number("x-y. 7", ',') == "x-y. 7");  // only a point between digits, a minus before one
}
