// The energy-surface panel: H(phi, v) in 3-D.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& energy_surface_unit();
}  // namespace kyvadlo::scene::panels
