// The phase-point animation panel: states moving in the phase plane.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& phase_point_unit();
}  // namespace kyvadlo::scene::panels
