// The pendulum animation panel: single pendulums swinging with trails.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& pendulum_unit();
}  // namespace kyvadlo::scene::panels
