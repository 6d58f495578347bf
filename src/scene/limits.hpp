// What a scene may ask for before it is refused, and the estimate of its integration work.
// The defaults keep a scene within hours on a small machine; each is raised on the command
// line (--max-pixels, --max-frames, --max-steps). The memory bounds (points, curves, grid
// cells) are fixed: each is far above what a picture can show.
#pragma once

#include "sim/params.hpp"

#include <string>

namespace kyvadlo::scene {

struct panel_spec;
struct scene;

struct limits {
    double max_pixels = 2.5e8;      // pixels of a figure's PNG (width x height at its dpi)
    long long max_frames = 216000;  // frames of an animation (an hour at 60 fps)
    double max_steps = 1e11;        // integration steps the whole scene is estimated to need
};

// The largest values each --max-* option accepts (a NaN or an infinity is no limit).
inline constexpr double max_pixels_ceiling = 1.1e9;   // Cairo's 32767 x 32767
inline constexpr double max_frames_ceiling = 1e7;  // the timeline's and the shards' frame indices
inline constexpr double max_steps_ceiling = 1e18;

// Memory bounds of one scene, summed over its panels.
inline constexpr double max_curves = 5000;           // energy levels and trajectories of phase portraits
inline constexpr double max_moving_points = 250000;  // an animation's motions, cloud points and fans
inline constexpr double max_grid_cells = 6.4e7;      // flip-map cells (8 bytes each)

// The most parts a render may be split into (--shard I/N, a manifest's `of`).
inline constexpr long long max_shards = 100000;
// Throws a usage_error naming `where` when a manifest's shard count is outside 1..max_shards.
void check_shard_count(long long of, const std::string& where);

// Steps of `trajectories` integrations over `seconds` at tolerance `tol`: 4 tol^(-1/5) steps
// a period (dopri5 measured 1.4 to 3.7 times tol^(-1/5) on the simple and the chaotic double
// pendulum), where a period is the small swing's (2 pi / omega) or, for a start spinning
// faster than omega, one turn at its speed.
double trajectory_steps(double omega, double fastest_speed, double trajectories, double seconds, double tol);

// About how many integration steps a panel needs. 0 for closed forms.
double estimated_steps(const scene& sc, const panel_spec& p);
// trajectory_steps with the scene model's small-swing omega (the panel kinds' estimates).
double integration_work(const scene& sc, double fastest_speed, double trajectories, double seconds, double tol);
// The fastest a double pendulum of energy e (J) can spin: all of |e| as the kinetic energy of
// the lighter bob on the shorter arm, rad/s.
double speed_of_energy(const sim::model& m, double e);

// Throws a usage_error (exit 2) when the scene's whole request is over a limit: the steps
// summed over its panels, its PNG's pixels, or a memory bound; the message names where.
void check_scene_limits(const scene& sc, const limits& lim);

// The same step check for a command-line computation (flipmap, lyapunov): `what` names it,
// `raise` says how to ask for more (an option, or "").
void check_steps(double steps, double max_steps, const std::string& what, const std::string& raise);

// Pixels a radian of angle moves on the scene's finest panel at its output size: an angle
// axis's pixels per radian, or a pendulum's bob (its panel spans 2.24 reaches across).
double pixels_per_radian(const scene& sc);

}  // namespace kyvadlo::scene
