// The double-pendulum animation panel: double pendulums swinging with trails.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& double_pendulum_unit();
}  // namespace kyvadlo::scene::panels
