// The data panel: columns of CSV files (kyvadlo simulate's among them) drawn against each other.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {
const panel_unit& data_unit();
}  // namespace kyvadlo::scene::panels
