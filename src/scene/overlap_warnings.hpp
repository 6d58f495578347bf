// Warnings of a figure's legends and page texts that hide something drawn: measured on the
// laid-out page (render::figure_overlaps) and put at the scene's `legend` key or [[text]].
#pragma once

#include "render/figure.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace kyvadlo::scene {

// One warning for each legend or [[text]] of `sc` that covers a curve sample, an annotation, a
// legend or another text of `fig` (sc's figure, built). It reads the figure only, so that it can
// run beside the figure's drawing.
std::vector<std::string> overlap_warnings(const scene& sc, const render::figure& fig);

}  // namespace kyvadlo::scene
