// What an animation panel kind plans and draws a frame from: its motions in the animation's
// motion_states, what stays still, and the frame being drawn.
#pragma once

#include "render/figure.hpp"
#include "scene/scene.hpp"
#include "sim/motion_states.hpp"

#include <array>
#include <string>
#include <vector>

namespace kyvadlo::scene {

// An animation panel planned.
struct panel_plan {
    const panel_spec* spec = nullptr;
    sim::model m;                                    // the panel's model
    std::size_t first_motion = 0, motion_count = 0;  // its motions in the animation's motion_states
    std::vector<render::polyline> static_curves;     // level curves (phase point)
    std::vector<render::polyline> separatrix;
    double reach = 1;                                // largest distance of a bob from the pivot, m
    std::string note;                                // shown under the panel's title (a mode's period)
};

// One frame, as a panel draws it.
struct frame_view {
    const scene& sc;
    const std::vector<double>& times;  // every frame's time, s
    long long k;                       // the frame drawn
    long long first;                   // the first frame of the panel's trail
    bool fixed;                        // describe the layers that stay the same too
    const sim::motion_states::window& xs;
};

namespace panels {

render::color with_alpha(render::color c, double a);
// A fading trail: the last positions split into alpha bins, one path per bin.
void add_trail(render::panel& out, const std::vector<render::point>& pts, render::color c, double width);
// The panel's pendulums (single or double) at a fixed scale, with trails, rods, bobs and an
// overlay of the model's parameters and the first motion's energy.
void draw_pendulums(const frame_view& f, const panel_plan& pp, render::panel& out);
// One integrated motion of the panel's model from each start.
void add_motions(const panel_plan& pp, const std::vector<std::array<double, 4>>& starts, std::vector<sim::motion>& motions);
bool always(const panel_spec&);

}  // namespace panels

}  // namespace kyvadlo::scene
