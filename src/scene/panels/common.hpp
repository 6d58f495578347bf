// What several panel kinds share: the axes, the legend, markup checks and a few readers, each
// declared and read in one place.
#pragma once

#include "render/contour.hpp"
#include "scene/keys.hpp"
#include "scene/panels/animation_panel.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"
#include "sim/period.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::scene::panels {

// An axis table (x or y): range, ticks, scale, label. `def` says the kind's default.
key_decl axis_key(std::string name, std::string quantity, std::string unit, std::string def);
// The usual axes: x an angle over [-3.5, 3.5] rad labelled φ, y an angular velocity over
// [-3ω, 3ω] labelled v.
key_decl x_phase_key();
key_decl y_phase_key();
key_decl legend_key();

// The usual axes' defaults for model m.
axis_spec default_x(const sim::model& m);
axis_spec default_y(const sim::model& m);
axis_spec read_axis(const table_reader& panel, std::string_view key, quantity q, axis_spec def);
// A value on axis a (node n of key `key` of t), in a's units; a value with a unit on an axis of
// plain numbers is refused with the axis's unitless_note.
double axis_value(const table_reader& t, const toml::node& n, std::string_view key, const axis_spec& a);
// An array of values on axis a.
std::vector<double> axis_values(const table_reader& t, std::string_view key, const axis_spec& a);
render::panel::legend_pos read_legend(const table_reader& r);

// Period panels: x the amplitude over [0, 90 deg] with degree ticks, y over [0, 1] unlabelled.
axis_spec period_x();
axis_spec period_y();
key_decl period_x_key();
key_decl approximations_key();
key_decl markers_key();

// The rig figures' own keys (rig-simple, rig-double).
struct rig_options : panel_options {
    double phi = 0, gamma = 0;  // rad
    bool forces = true;         // rig-double has no such key: it always draws them
};
// Rig panels: the arms of the scene's model at the panel's angles, as a diagram without axes.
void build_rig(const scene& sc, const rig_options& o, render::panel& out, render::rig_layer::kind which);
// `approximations`: names of sim::period_approximations() or "all"; T0, lima-arun, bernoulli
// when absent.
std::vector<std::string> read_approximations(const table_reader& r);

// Chaos panels: the double model, and `tol` of the integration.
key_decl tol_key();
double read_chaos_tol(const table_reader& r, const sim::model& m);

key_decl trail_key();
key_decl trail_width_key();
// Animation rigs: `bob_colors`, the bobs' colours cycled (a double pendulum's upper, lower, ...).
key_decl bob_colors_key();
void read_bob_colors(const table_reader& r, motion_options& p);
key_decl panel_model_key();
key_decl sweep_key(std::string def, std::string allowed, std::string meaning);

// The angle scale of a panel whose x axis is an angle, and of a pendulum's bob (the panel spans
// 2.24 reaches across).
double x_axis_pixels_per_radian(const panel_spec& p, const panel_options&, double w, double h);
double bob_pixels_per_radian(const panel_spec& p, const panel_options&, double w, double h);
// An animation panel's motions over the whole video, integrated at 1e-10.
double motion_steps(const scene& sc, const panel_spec& p, const motion_options& own);

const sim::period_approximation& find_approximation(const std::string& name);
// An approximation's legend text in the scene's language.
std::string approximation_legend(const std::string& name, const std::string& lang);
// Amplitudes across the x axis, about one per 0.75 pt; the first moved off 0.
std::vector<double> amplitudes(const scene& sc, const panel_spec& p);

// Phase planes: the model's energy (sim::energy) on an nx x ny grid over the panel's axes, and
// the separatrix H = w^2 from its closed form v = +-2 w cos(phi/2), n + 1 points a branch over
// [x_min, x_max]; figures and animations draw the same ones.
render::grid2d energy_grid(const sim::model& m, const panel_spec& p, int nx, int ny);
// The highlight stroke of the scene's style (the separatrix), and a solid stroke of a series.
render::stroke highlight(const scene& sc);
render::stroke solid(int series = 0);
// Marks a panel's layers from index `first` on as moving (an animation frame's parts that change).
void mark_moving(render::panel& out, std::size_t first);
// The model's vector field (phi', v') on the phase plane, with the coefficients of the equations
// that are integrated (the simple, damped and linear models).
render::oscillator_field vector_field(const sim::model& m);
std::vector<render::polyline> separatrix_curves(double w, double x_min, double x_max, int n);
// Whether the simple pendulum's level curve H = h (ω = w, H = v²/2 − ω² cos φ) comes within
// `gap_pt` of the separatrix H = ω² on a page of `pt_x` pt per radian and `pt_v` pt per rad/s,
// to first order in h − ω²: such a curve reads as a doubled separatrix (numerics.md,
// "Level curves beside the separatrix").
bool hugs_separatrix(double h, double w, double pt_x, double pt_v, double gap_pt);
// The gap, pt, under which a level curve of width `level_pt` beside a separatrix of width
// `separatrix_pt` reads as a doubled separatrix: the strokes closer than a line width.
inline double separatrix_gap_pt(double level_pt, double separatrix_pt) { return 0.5 * (level_pt + separatrix_pt) + level_pt; }

// A bare number for an angle beyond a full turn (120 meaning degrees is 120 rad, 19 turns): a
// warning into `warnings` that names file:line:column and suggests the degrees.
void warn_bare_turns(const table_reader& r, const toml::node& angle, std::string_view key, std::vector<std::string>& warnings);

void check_markup_at(const table_reader& r, std::string_view key, const std::string& markup);
// An amplitude sweep [from, to], 0 < from < to < 180 deg.
std::array<double, 2> read_sweep(const table_reader& r);
// The starts of shown motions: [[phi0, dphi0], ...], or with `two` [[phi0, dphi0, gamma0, dgamma0], ...].
std::vector<std::array<double, 4>> read_motions(const table_reader& r, bool two, bool generated);
// A warning in p.warnings for each start [phi0, v0] of `starts` that lies off the panel's phase
// axes (p.x an angle, p.y an angular velocity), suggesting "120deg" (or "120deg/s") where a bare
// number read as degrees would lie inside them.
void warn_starts_off_axes(const table_reader& r, panel_spec& p);
// A single-pendulum panel's own model (`model`), which needs a single-pendulum scene model.
std::optional<sim::model_kind> read_panel_model(const table_reader& r, const sim::model& m);

}  // namespace kyvadlo::scene::panels
