// The period-errors panel: relative errors of period approximations.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& period_errors_unit();
}  // namespace kyvadlo::scene::panels
