// What a figure's legends and page texts hide, measured on the laid-out page, for the scene
// stage's warnings.
#pragma once

#include "render/coverage.hpp"
#include "render/figure.hpp"
#include "render/style.hpp"

#include <cstddef>
#include <vector>

namespace kyvadlo::render {

struct figure_overlap {
    enum class what { legend, page_text } which = what::legend;
    std::size_t index = 0;  // the panel (legend) or the page text
    coverage c;             // the curve samples and texts (annotations, legends, other texts) it covers
};

// Each legend drawn inside a plot that covers a curve sample or a text of its panel, and each
// page text (of those drawn with the figure, not moving) that covers a curve sample, an
// annotation, a legend or another page text; in the order of the panels, then of the texts.
std::vector<figure_overlap> figure_overlaps(const figure& fig, const style& st);

}  // namespace kyvadlo::render
