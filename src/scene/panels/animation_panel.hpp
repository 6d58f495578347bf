// What an animation panel kind plans and draws a frame from: its motions in the animation's
// motion_states, what stays still, and the frame being drawn.
#pragma once

#include "render/figure.hpp"
#include "scene/scene.hpp"
#include "sim/motion_states.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace kyvadlo::scene {

// What every animation panel kind's keys say about the motions it shows: its starts, trails,
// model and the starts generated as a fan (double pendulum) or a cloud (phase point). A kind
// derives its own keys from it.
struct motion_options : panel_options {
    // the start (phi0, dphi0) or (phi0, dphi0, gamma0, dgamma0) of each shown motion
    std::vector<std::array<double, 4>> motions;
    double trail = 0;                          // s of fading trail (trail_key's default unless given)
    double trail_width = 0;                    // pt (pixels of a frame); 0: trail_width_key's default
    std::vector<render::color> bob_colors;     // rigs: the bobs' colours, cycled (empty: each its trail's)
    std::optional<sim::model_kind> model_kind; // this panel's model instead of the scene's
    std::array<double, 4> cloud{0, 0, 0, 0};   // phase point: phi range and v range of a cloud of starts
    int cloud_count = 0;                       // ... of this many points (0: no cloud)
    int fan_count = 0;                         // double pendulum: copies of the first start ...
    double fan_spread = 0;                     // ... whose phi0 differ by this, rad, coloured by index
};

// An animation panel planned.
struct panel_plan {
    const panel_spec* spec = nullptr;
    sim::model m;                                    // the panel's model
    std::size_t first_motion = 0, motion_count = 0;  // its motions in the animation's motion_states
    std::vector<render::polyline> static_curves;     // level curves (phase point)
    std::vector<render::polyline> separatrix;
    std::vector<render::polyline> step_points;       // stroboscope-trace: each drive step's points after its transient
    // The panel's page scale (pt per unit of x and of y, about: the panel's share of the frame)
    // and the gap under which a level curve beside the separatrix is left out (phase point).
    double pt_x = 0, pt_y = 0, separatrix_gap_pt = 0;
    double reach = 1;                                // largest distance of a bob from the pivot, m
    // Rig panels: the box the bobs reach over the whole video (m, the pivot at the origin, y up,
    // the pivot inside: x0, x1, y0, y1), and the panel's drawing area (pt), so that one scale
    // fits the motion into it for every frame.
    std::array<double, 4> box{0, 0, 0, 0};
    double area_w_pt = 0, area_h_pt = 0;
    double overlay_w_pt = 0;  // the overlay's width, pt (measured at the start's energy, with room to spare)
    // The overlay's lines ([video] overlay: the parameters, the energy) and their font size, pt.
    bool show_parameters = true, show_energy = true;
    double overlay_pt = 9;
    bool model_apart = false;  // the energy's model on a line of its own (a narrow panel)
    std::string lang = "cs";
    // Each motion's palette colour (not a fan's or a cloud's): one a distinct model and start
    // across the scene's panels, so that a pendulum and its phase point share one and panels
    // side by side showing other motions take the palette's next ones.
    std::vector<std::size_t> colours;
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
// A fading trail: the last positions split into `bins` alpha bins, one path per bin; its colour
// made to stand out from the background (render::with_contrast).
inline constexpr int trail_bins = 16, fan_trail_bins = 8;
void add_trail(render::panel& out, const std::vector<render::point>& pts, render::color c, double width, const render::style& st,
               int bins = trail_bins);
// A trail's width, pt: the panel's trail_width, else `usual` line widths or a quarter of a
// percent of the frame's height, whichever is wider (a fan's many trails: `usual` line widths).
double trail_width(const frame_view& f, const motion_options& own, double usual);
// The panel's pendulums (single or double) at a fixed scale, with trails, rods, bobs and an
// overlay of the model's parameters and the first motion's energy.
void draw_pendulums(const frame_view& f, const panel_plan& pp, const motion_options& own, render::panel& out);
// The bobs' positions in the panel (m, pivot at the origin, y up): the upper (or only) one and,
// for the double pendulum, the lower one.
render::point bob1(const sim::model& m, const sim::state4& x);
render::point bob2(const sim::model& m, const sim::state4& x);
// Each bob's colour for motion `index` of a panel (upper, lower): bob_colors cycled, else the
// palette from the motion's `colour` (panel_plan::colours; a fan: the colour map by index, both
// alike).
std::array<render::color, 2> bob_colors(const panel_spec& p, bool two, const render::style& st, std::size_t index, std::size_t count,
                                        std::size_t colour);
// How many page points a metre of the panel is, and the panel's data ranges, for the box and area.
struct rig_fit {
    double pt_per_m = 1;
    render::point lo, hi;  // the data ranges' corners, m
    double strip_pt = 0;   // the overlay's strip below the motion, pt (0: none, or the overlay beside it)
    bool overlay = false;         // the overlay shown
    bool overlay_beside = false;  // beside the motion, not below it
};
rig_fit fit_rig(const panel_plan& pp);
// Whether a rig panel has an overlay of parameters and energy (not over a fan; fit_rig leaves
// out one that does not fit), and its two lines for energy `e`.
bool has_overlay(const panel_plan& pp);
// The lines shown, top to bottom: the parameters and the energy naming its model (on a line of
// its own with model_apart), in the panel's language, as [video] overlay asks.
// `drive`: a driven model's amplitude shown (the model's unless given: a drive in steps).
std::vector<std::string> overlay_lines(const panel_plan& pp, double e, std::optional<double> drive = std::nullopt);
// One integrated motion of the panel's model from each start.
void add_motions(const panel_plan& pp, const std::vector<std::array<double, 4>>& starts, std::vector<sim::motion>& motions);
// The same for a panel that shows the driven model too: a driven motion at the frame `times`
// by sim::stepped_drive_states, carried across the scene's [model] drive_steps.
void add_motions(const scene& sc, const std::vector<double>& times, const panel_plan& pp, const std::vector<std::array<double, 4>>& starts,
                 std::vector<sim::motion>& motions);
// The tolerance of a motion with its drive in steps (absolute, per step): the stroboscope's.
inline constexpr double stepped_drive_tol = 1e-10;
bool always(const panel_spec&, const panel_options&);

}  // namespace panels

}  // namespace kyvadlo::scene
