// The linearized-portrait panel: the model linearised about each equilibrium.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& linearized_portrait_unit();
}  // namespace kyvadlo::scene::panels
