// The flip-map panel: the double pendulum's flip times over the starts from rest.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& flip_map_unit();
}  // namespace kyvadlo::scene::panels
