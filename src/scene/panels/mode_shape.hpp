// The mode-shape panel: a normal mode of the double pendulum.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& mode_shape_unit();
}  // namespace kyvadlo::scene::panels
