// Tick positions and labels: nice numbers, multiples of pi, degrees, decades.
#pragma once

#include "render/figure.hpp"

#include <string>
#include <vector>

namespace kyvadlo::render {

struct tick {
    double value = 0.0;  // in data units
    std::string label;   // Pango markup; empty for minor ticks
    bool major = true;
};

// Ticks for [lo, hi] of the axis kind; about `target` major ticks.
std::vector<tick> make_ticks(const axis& a, int target = 6);

// A number as a tick label with `decimals` digits after the point and a true minus sign
// (U+2212); -0 is written 0.
std::string format_tick_number(double v, int decimals);

// k pi / d in lowest terms as a label: "0", "π", "−π/2", "3π/2", "2π".
std::string pi_label(long numerator, long denominator);

}  // namespace kyvadlo::render
