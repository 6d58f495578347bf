// The phase-portrait panel: level curves or trajectories in the phase plane.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& phase_portrait_unit();
}  // namespace kyvadlo::scene::panels
