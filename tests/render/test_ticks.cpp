#include "render/ticks.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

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

namespace {
std::vector<std::string> labels_of(const std::vector<tick>& t, bool major = true) {
    std::vector<std::string> out;
    for (const auto& x : t)
        if (x.major == major) out.push_back(x.label);
    return out;
}
}  // namespace

TEST_CASE("ticks: no trailing zero the label does not need, or the style's fixed decimals") {
    // A step of 2.5 needs a decimal on the odd multiples only.
    CHECK(labels_of(make_ticks(axis{10, 20, axis_scale::linear, tick_kind::automatic, ""}, 4, ',')) ==
          std::vector<std::string>{"10", "12,5", "15", "17,5", "20"});
    CHECK(labels_of(make_ticks(axis{0, 1, axis_scale::linear, tick_kind::automatic, ""}, 5)) ==
          std::vector<std::string>{"0", "0.2", "0.4", "0.6", "0.8", "1"});
    // Fixed decimals: every label alike.
    CHECK(labels_of(make_ticks(axis{10, 20, axis_scale::linear, tick_kind::automatic, ""}, 4, ',', 1)) ==
          std::vector<std::string>{"10,0", "12,5", "15,0", "17,5", "20,0"});
}

TEST_CASE("ticks: a rule's step, values and minor ticks, labelled as the axis's kind") {
    const double pi = std::numbers::pi;
    axis deg{-pi, pi, axis_scale::linear, tick_kind::degrees, ""};
    deg.rule.step = pi / 6;  // 30°
    deg.rule.minor = 2;
    const auto d = make_ticks(deg);
    CHECK(labels_of(d) == std::vector<std::string>{"\u2212180°", "\u2212150°", "\u2212120°", "\u221290°", "\u221260°", "\u221230°", "0°",
                                                   "30°", "60°", "90°", "120°", "150°", "180°"});
    CHECK(labels_of(d, false).size() == 24);  // two between each two of the 13
    for (const auto& x : d)
        if (!x.major) CHECK(std::fabs(std::remainder(x.value, pi / 18)) < 1e-12);  // every 10°
    axis at{-1, 4, axis_scale::linear, tick_kind::pi, ""};
    at.rule.values = {pi, 0, pi / 2, 5};  // 5 lies outside: not drawn; sorted
    CHECK(labels_of(make_ticks(at)) == std::vector<std::string>{"0", "π/2", "π"});
    axis plain{0, 10, axis_scale::linear, tick_kind::automatic, ""};
    plain.rule.step = 2.5;
    CHECK(labels_of(make_ticks(plain)) == std::vector<std::string>{"0", "2.5", "5", "7.5", "10"});
    axis logv{1e-3, 10, axis_scale::log, tick_kind::automatic, ""};
    logv.rule.values = {0.01, 1};
    CHECK(labels_of(make_ticks(logv)) == std::vector<std::string>{"0.01", "1"});
}
