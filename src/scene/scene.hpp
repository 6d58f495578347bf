// A scene file parsed once into plain, resolved data: every default, unit, language and style
// field settled. Later stages never read files or look up defaults.
#pragma once

#include "scene/limits.hpp"
#include "scene/timeline.hpp"

#include "core/error.hpp"
#include "core/units.hpp"
#include "render/figure.hpp"
#include "render/style.hpp"
#include "render/surface.hpp"
#include "sim/integrate.hpp"
#include "scene/panels/annotations.hpp"
#include "scene/panels/curve_style.hpp"
#include "sim/params.hpp"

#include <array>
#include <optional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::scene {

enum class panel_kind {
    rig_simple,           // Figure 2.1
    rig_double,           // Figure 5.1
    phase_portrait,       // Figures 3.1, 3.2, 4.1: level curves or trajectories of the model
    linearized_portrait,  // Figures 4.5, 4.6: the model linearised about each equilibrium
    period_curves,        // Figure 4.3: T and approximations against the amplitude
    period_errors,        // Figure 4.4: relative errors of approximations against the amplitude
    energy_surface,       // Figure 4.2: H(phi, v) as a surface with the plane h = w^2
    mode_shape,           // the double pendulum's normal modes
    flip_map,             // time until either arm flips, over (phi0, gamma0) from rest
    poincare,             // a Poincare section (gamma, gamma') at phi = 0, phi' > 0
    lyapunov_energy,      // the largest Lyapunov exponent against the energy
    lyapunov_convergence, // the running exponent of both methods against time
    spectrum,             // the amplitudes of the harmonics of phi(t) for given starts
    // animation panels (a scene with [video])
    pendulum_motion,      // the pendulum swinging, at a fixed scale, with a fading trail of the bob
    phase_point,          // the state moving along its level curve of H in the phase plane
    double_motion,        // the double pendulum with fading trails of both bobs
    period_trace,         // T/T0 and approximations traced as the amplitude sweeps
    // figure panels of curves, each a [[panel.curve]]
    time_series,          // a quantity of a motion against time
    data,                 // columns of a CSV file against each other
    legend                // a key of its own, for panels that share their curves' looks
};

// An animation's frames and encoding.
struct video_spec {
    int width = 1280, height = 720;  // pixels, even
    int fps_num = 30, fps_den = 1;   // frames per second, exact
    long long frames = 0;            // duration * fps, rounded
    int crf = 20;
    std::string preset = "veryfast";
    std::string format = "mp4";      // mp4 | webm | png (a numbered PNG sequence)
    timeline clock;                  // video time -> simulation time (speed, segments, holds)
    bool show_speed = false;         // the speed beside the time label
    double title_card = 0;           // s of video showing the title large (0: none)
    std::string subtitle;            // markup under the title card's title
};

// A [[text]]: the item as drawn, and when (video seconds) in an animation.
struct text_spec {
    render::page_text item;
    bool timed = false;              // false: on every frame, drawn with the background
    double at = 0, until = 0;        // s of video time, until > at (timed only)
    double fade_in = 0, fade_out = 0;
};

struct axis_spec {
    double min = 0, max = 1;
    render::axis_scale scale = render::axis_scale::linear;
    render::tick_kind ticks = render::tick_kind::automatic;
    std::string label;
    kyvadlo::quantity q = kyvadlo::quantity::plain;  // the units its values are written in
};

// One [[panel.curve]] of a time-series or data panel.
struct curve_spec {
    file_loc loc;                       // the curve's table
    std::string label;                  // markup; empty: not in the legend
    render::stroke stroke;              // colour, dash and width as given, else the style's by series
    // time-series
    std::string quantity;               // phi | dphi | gamma | dgamma | energy | energy-error
    std::array<double, 4> start{0, 0, 0, 0};  // phi0, dphi0, gamma0, dgamma0 (rad, rad/s)
    sim::model model;                   // the curve's own model, else the scene's
    sim::method how = sim::method::automatic;
    double tol = 1e-10;                 // adaptive methods' tolerance (and the default fixed step's)
    double step = 0;                    // fixed step of rk4 and symplectic, s; 0: from tol
    // data: the (x, y) rows of the file (those its `where` keeps), in its order, and their look
    std::vector<render::point> points;
    render::marker_kind marker = render::marker_kind::none;  // a marker on every point
    double marker_size_pt = 4;                               // across
    bool line = true;                                        // false: the markers only
};

struct panel_spec {
    panel_kind kind = panel_kind::phase_portrait;
    file_loc loc;
    std::array<double, 4> position{0, 0, 1, 1};  // left, top, width, height (fractions)
    std::string title;
    axis_spec x, y;
    render::panel::legend_pos legend = render::panel::legend_pos::none;
    file_loc legend_loc;                    // where `legend` is set, for the warning when nothing is labelled
    std::vector<panels::annotation> annotations;
    // The panel's curves' styles by series index (phase portraits: one a trajectory, the starts'
    // first); a curve beyond them takes the style's defaults.
    std::vector<panels::curve_style> curve_styles;
    // phase portraits
    bool trajectories = false;              // false: level curves of the energy
    std::vector<double> levels;             // energy levels (1/s^2); empty: level_count even levels
    int level_count = 12;
    std::vector<std::array<double, 2>> starts;  // (phi0, dphi0) of trajectories
    double duration = 10;                   // s, of each trajectory without its own
    std::vector<double> durations;          // s, of each trajectory (as starts)
    bool separatrix = false;                // highlight H = w^2
    int arrows = 0;                         // arrows per curve
    std::string field = "none";             // none | quiver | streamlines: the vector field
    bool heatmap = false;                   // the energy as a heat map with a colour bar
    std::string heatmap_label;              // the colour bar's label
    bool level_labels = false;              // the level's value on each level curve
    // periods
    std::vector<std::string> approximations;  // names from sim::period_approximations()
    bool exact = true;                        // draw the exact T
    bool markers = false;                     // markers (circle, square, ...) on the approximations
    // rigs and modes
    double phi = 0.6, gamma = 0.3;            // rad
    bool forces = true;
    std::string mode = "in-phase";
    std::string period_label;                 // markup before the periods in mode panels
    // chaos
    int size = 120;                            // flip map: starts per side
    double t_max = 0;                          // flip map: longest time, s (resolved: 100 sqrt(l1/g) unless given)
    double tol = 1e-8;                         // integration tolerance of chaos panels
    double energy = 0;                         // Poincare: the energy, J
    int count = 12;                            // Poincare: starts; Lyapunov: energies
    std::vector<double> energies;              // Lyapunov: [min, max] of the energy, J
    // animation: the start (phi0, dphi0) or (phi0, dphi0, gamma0, dgamma0) of each shown motion
    std::vector<std::array<double, 4>> motions;
    double trail = 1.0;                        // s of fading trail
    std::vector<render::color> bob_colors;     // animation rigs: the bobs' colours, cycled (empty: each its trail's)
    std::optional<sim::model_kind> model_kind; // animation: this panel's model instead of the scene's
    std::array<double, 2> sweep{0, 0};         // amplitude swept over the video, rad (pendulum, period-trace)
    std::array<double, 4> cloud{0, 0, 0, 0};   // phase flow: phi range and v range of a cloud of starts
    int cloud_count = 0;                       // ... of this many points (0: no cloud)
    int fan_count = 0;                         // animation: copies of the first start ...
    double fan_spread = 0;                     // ... whose phi0 differ by this, rad, coloured by index
    // a sharded panel's grid (panel_unit::shards) assembled by `kyvadlo merge` or computed by the
    // command line (empty: the build computes it)
    std::shared_ptr<const std::vector<double>> joined_rows;
    // surface
    double azimuth = -37.5, elevation = 30, z_min = 0, z_max = 1;
    std::string z_label, plane_label;
    // time-series and data
    std::vector<curve_spec> curves;
    bool x_auto = false, y_auto = false;       // the axis's range from the curves (none given)
    std::string data_root;                     // data: the folder its files must lie in (--data-root; "": the scene's)
    // spectrum (starts and duration above): the linear model's line at w / 2 pi, and its look
    bool linear_line = true;
    render::stroke linear_stroke;              // unset colour: the style's grey
    std::string linear_label;                  // markup; empty: the default legend text
    // Values allowed but likely mistakes, each "file:line:column: ...": the command line prints them.
    std::vector<std::string> warnings;
};

struct scene {
    std::string file;        // the scene file as given
    std::string name;        // output base name (the file's stem unless set)
    std::string title;       // in the chosen language; PDF metadata
    std::string lang = "cs";
    render::style style;     // resolved: the named style with the scene's overrides
    double width_pt = 425.2, height_pt = 255.1;
    double dpi = 300;
    std::vector<render::format> formats{render::format::svg, render::format::pdf, render::format::png};
    sim::model model;
    std::vector<panel_spec> panels;
    bool panel_letters = false;  // (a), (b), ... at each panel's top left, in reading order
    bool animation = false;  // a [video] table makes the scene an animation
    video_spec video;
    bool show_title = false;         // the title above the panels
    std::vector<text_spec> texts;    // [[text]], in order
};

struct parse_options {
    std::string lang = "cs";                 // cs | en
    std::string style_override;              // --style NAME: replaces the scene's style
    std::vector<std::string> style_dirs;     // where "NAME" is looked up as NAME.toml
    double dpi = 0;                          // > 0: replaces the scene's PNG resolution
    kyvadlo::scene::limits limits;           // what a scene may ask for
    std::string data_root;                   // data panels may read files below this folder; "": the scene's folder
};

// Parses and validates a scene file; throws usage_error naming file:line:column.
scene parse_scene_file(const std::string& path, const parse_options& opt);
// The same for a scene's text in memory; `path` names it in messages.
scene parse_scene_text(std::string_view text, const std::string& path, const parse_options& opt);

// Reads a style file (styles/NAME.toml) over the defaults.
render::style load_style(const std::string& name_or_path, const std::vector<std::string>& dirs);

}  // namespace kyvadlo::scene
