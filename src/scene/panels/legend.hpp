// The legend panel: a key of its own, for the panels of a figure that share their curves' looks.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& legend_unit();
}  // namespace kyvadlo::scene::panels
