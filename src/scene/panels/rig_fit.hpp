// The rig kinds' fitting hooks (pendulum, double-pendulum): the drawing area a rig panel gets on
// the page, the overlay beside its motion, and the box its bobs reach, which sets the one scale
// the video keeps.
#pragma once

#include "scene/panels/animation_panel.hpp"

#include <array>
#include <vector>

namespace kyvadlo::scene::panels {

// The kinds' `fit` and `reach` hooks (panel_unit.hpp).
// The panel's plot area on the page (its title and note above it) and, with an overlay, the
// overlay's width measured at the first motion's starting energy, with room for a digit more.
void fit_rig_area(const scene& sc, panel_plan& pp, const motion_options& own, const std::vector<sim::motion>& motions);

// Widens `box` [x0, x1, y0, y1] (m) to the bobs of state x.
void widen_rig_box(const panel_plan& pp, const motion_options& own, const sim::state4& x, std::array<double, 4>& box);

}  // namespace kyvadlo::scene::panels
