// Tick positions and labels: nice numbers, multiples of pi, degrees, decades.
#pragma once

#include "render/figure.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::render {

struct tick {
    double value = 0.0;  // in data units
    std::string label;   // Pango markup; empty for minor ticks
    bool major = true;
};

// Ticks for [lo, hi] of the axis kind, or those its rule sets; about `target` major ticks;
// `decimal` separates the labels' fractions ('.' or ','). A number label has as few decimals as
// it needs (10, 12.5, 15), or exactly `decimals` when that is 0 or more.
std::vector<tick> make_ticks(const axis& a, int target = 6, char decimal = '.', int decimals = -1);

// A number as a tick label with `decimals` digits after the separator `decimal` and a true
// minus sign (U+2212); -0 is written 0.
std::string format_tick_number(double v, int decimals, char decimal = '.');

// A number that fmt wrote ("-1.25", "2.5e-03") as a figure writes it: the point between digits
// replaced by `decimal`, a minus sign before a digit by U+2212.
std::string figure_number(std::string_view formatted, char decimal);

// k pi / d in lowest terms as a label: "0", "π", "−π/2", "3π/2", "2π".
std::string pi_label(long numerator, long denominator);

}  // namespace kyvadlo::render
