// The poincare panel: a Poincare section of the double pendulum.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& poincare_unit();
}  // namespace kyvadlo::scene::panels
