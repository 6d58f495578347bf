// Which palette colour and which dash pattern a curve that sets neither takes, by its series
// index in its panel: the one rule the drawing, the legend and every writer of styled curves
// follow, so that curves stay apart in colour and, for black-and-white print, in dash.
#pragma once

#include <cstddef>

namespace kyvadlo::render {

struct series_slot {
    std::size_t color = 0;  // index into the palette
    std::size_t dash = 0;   // index into the dash cycle
};

// Series n of a palette of `colors` (P) and a cycle of `dashes` (D) patterns (0 counts as 1):
// colour n mod P and dash n mod D while those pairs stay distinct (the first lcm(P, D) series),
// then the dash shifted by one for each further lcm(P, D) series, so that every one of the
// first P·D series has a (colour, dash) pair of its own; after P·D series the pairs repeat.
series_slot series_slot_of(std::size_t colors, std::size_t dashes, int series);

}  // namespace kyvadlo::render
