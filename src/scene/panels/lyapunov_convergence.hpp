// The lyapunov-convergence panel: the running Lyapunov exponent against time.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& lyapunov_convergence_unit();
}  // namespace kyvadlo::scene::panels
