// The period-curves panel: the period against the amplitude.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& period_curves_unit();
}  // namespace kyvadlo::scene::panels
