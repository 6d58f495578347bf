// The stroboscope-trace kind's options, read by the tests that check a scene's captions against
// the points it shows.
#pragma once

#include "scene/panels/animation_panel.hpp"
#include "scene/scene.hpp"

namespace kyvadlo::scene::panels {

// Its one motion is motions[0], from `start` (phi0, dphi0, 0, 0).
struct stroboscope_trace_options : motion_options {
    long transient = 40;  // drive periods after the start and each drive step before its points show
};

// The first drive period whose point the panel shows in step `step` (0: before the first of
// [model] drive_steps): the step's first period plus the transient.
long first_shown_period(const scene& sc, long transient, std::size_t step);

}  // namespace kyvadlo::scene::panels
