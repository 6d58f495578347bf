// The period-trace animation panel: the period ratio traced over an amplitude sweep.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& period_trace_unit();
}  // namespace kyvadlo::scene::panels
