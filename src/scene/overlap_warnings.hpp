// Warnings of a figure's legends and page texts that hide something drawn: measured on the
// laid-out page (render::figure_overlaps) and put at the scene's `legend` key or [[text]].
#pragma once

#include "render/figure.hpp"
#include "scene/scene.hpp"

namespace kyvadlo::scene {

// Appends to fig.warnings one warning for each legend or [[text]] of `sc` that covers a curve
// sample, an annotation, a legend or another text of `fig` (sc's figure, built).
void warn_overlaps(const scene& sc, render::figure& fig);

}  // namespace kyvadlo::scene
