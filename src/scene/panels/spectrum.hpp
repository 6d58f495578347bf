// The spectrum panel: the amplitudes of the harmonics of phi(t) for given starts.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& spectrum_unit();
}  // namespace kyvadlo::scene::panels
