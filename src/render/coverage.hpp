// What a box on the page (a legend, a page text) covers of what a figure shows: its curves'
// samples and its texts. The legend's "best" place and the warnings of a legend or a text
// that hides something both count with this.
#pragma once

#include "render/draw.hpp"
#include "render/figure.hpp"

#include <cstddef>
#include <vector>

namespace kyvadlo::render {

// What lies on a page that a box must not hide, in page coordinates (pt).
struct page_marks {
    // Points along the curves at most 1 pt apart (so a count is about a length in pt), and
    // each marker of a layer of markers alone.
    std::vector<point> samples;
    std::vector<rect> texts;  // annotations' and labels' boxes
};

struct coverage {
    std::size_t samples = 0;  // samples inside the box
    std::size_t texts = 0;    // texts whose box overlaps it
    bool any() const { return samples > 0 || texts > 0; }
};

// Whether two boxes share an area (touching edges do not).
bool overlaps(const rect& a, const rect& b);
coverage covered(const rect& box, const page_marks& marks);
// The candidate that covers the least: fewest texts first (a hidden label loses its meaning,
// a hidden stretch of curve rarely does), then fewest samples; the first such in the list.
std::size_t least_covered(const std::vector<rect>& candidates, const page_marks& marks);
// Appends the points of polyline `pl` (page coordinates) inside `clip`, with points added
// between two that lie more than 1 pt apart; non-finite points break the line.
void add_samples(const std::vector<point>& pl, const rect& clip, std::vector<point>& out);

}  // namespace kyvadlo::render
