// The time-series panel: quantities of motions (angles, rates, energy, its relative error)
// against time, each curve a [[panel.curve]] with its own start, model and method.
#pragma once

#include "scene/panels/panel_unit.hpp"
#include "sim/integrate.hpp"

#include <string>
#include <vector>

namespace kyvadlo::scene::panels {

const panel_unit& time_series_unit();

}  // namespace kyvadlo::scene::panels
