// The rig-simple panel: the single pendulum drawn as a diagram.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& rig_simple_unit();
}  // namespace kyvadlo::scene::panels
