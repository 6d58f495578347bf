// What several panel kinds share: the axes, the legend, markup checks and a few readers, each
// declared and read in one place.
#pragma once

#include "scene/keys.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

#include <array>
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
render::panel::legend_pos read_legend(const table_reader& r);

// Period panels: x the amplitude over [0, 90 deg] with degree ticks, y over [0, 1] unlabelled.
axis_spec period_x();
axis_spec period_y();
key_decl period_x_key();
key_decl approximations_key();
// `approximations`: names of sim::period_approximations() or "all"; T0, lima-arun, bernoulli
// when absent.
void read_approximations(const table_reader& r, panel_spec& p);

// Chaos panels: the double model, and `tol` of the integration.
key_decl tol_key();
void read_chaos_common(const table_reader& r, panel_spec& p, const sim::model& m);

key_decl trail_key();
key_decl panel_model_key();
key_decl sweep_key(std::string def, std::string allowed, std::string meaning);

// The angle scale of a panel whose x axis is an angle, and of a pendulum's bob (the panel spans
// 2.24 reaches across).
double x_axis_pixels_per_radian(const panel_spec& p, double w, double h);
double bob_pixels_per_radian(const panel_spec& p, double w, double h);
// An animation panel's motions over the whole video, integrated at 1e-10.
double motion_steps(const scene& sc, const panel_spec& p);

void check_markup_at(const table_reader& r, std::string_view key, const std::string& markup);
// An amplitude sweep [from, to], 0 < from < to < 180 deg.
std::array<double, 2> read_sweep(const table_reader& r);
// The starts of shown motions: [[phi0, dphi0], ...], or with `two` [[phi0, dphi0, gamma0, dgamma0], ...].
void read_motions(const table_reader& r, panel_spec& p, bool two, bool generated);
// A single-pendulum panel's own model (`model`), which needs a single-pendulum scene model.
void read_panel_model(const table_reader& r, panel_spec& p, const sim::model& m);

}  // namespace kyvadlo::scene::panels
