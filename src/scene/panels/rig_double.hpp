// The rig-double panel: the double pendulum drawn as a diagram.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& rig_double_unit();
}  // namespace kyvadlo::scene::panels
