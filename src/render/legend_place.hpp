// Internal to the drawing stage: what a panel shows that its legend must not hide, and the
// place of a legend = "best".
#pragma once

#include "render/coverage.hpp"
#include "render/draw_parts.hpp"

namespace kyvadlo::render::detail {

// The panel's curve samples (lines, level curves, arrows, reference lines) and its texts
// (annotations, band and line labels) on the page, for a plot at `plot`.
page_marks panel_marks(cairo_t* cr, const panel& p, const rect& plot, const style& st);
// Where a legend of `w` x `h` pt goes inside the plot at each place legend = "best" weighs:
// the four corners, then the middles of the right, left, bottom and top sides.
std::vector<rect> legend_candidates(const rect& plot, double w, double h, const style& st);
// Makes room in `plot` (the frame's box, before an equal aspect) for panel p's outside-right
// legend: beside the plot in one column, or, where that leaves the plot more area, in a band
// of as many columns as its width holds above it (a legend of a few rows beside a tall plot
// would leave the strip under it empty). Returns where it went and its size (box.w, box.h).
legend_layout outside_legend_room(cairo_t* cr, const std::vector<legend_entry>& entries, rect& plot, const style& st);
// Panel p's legend for its final plot: `room` from outside_legend_room for an outside-right
// one; nothing (box.w = 0) for a panel without a legend or entries.
legend_layout place_legend(cairo_t* cr, const panel& p, const rect& plot, const legend_layout& room, const style& st);
// The box a text placed on the page covers (its logical box with the padding of its box).
rect page_text_bounds(cairo_t* cr, const figure& fig, const page_text& t, const style& st);

}  // namespace kyvadlo::render::detail
