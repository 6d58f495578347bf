// The lyapunov-energy panel: the largest Lyapunov exponent against the energy.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& lyapunov_energy_unit();
}  // namespace kyvadlo::scene::panels
