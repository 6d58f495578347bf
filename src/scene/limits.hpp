// What a scene may ask for before it is refused, and the estimate of its integration work.
// The defaults keep a scene within hours on a small machine; each is raised on the command
// line (--max-pixels, --max-frames, --max-steps).
#pragma once

namespace kyvadlo::scene {

struct panel_spec;
struct scene;

struct limits {
    double max_pixels = 2.5e8;      // pixels of a figure's PNG (width x height at its dpi)
    long long max_frames = 216000;  // frames of an animation (an hour at 60 fps)
    double max_steps = 1e11;        // integration steps one panel is estimated to need
};

// About how many integration steps a panel needs: trajectories x periods x steps a period, with
// 4 tol^(-1/5) steps a period of the small swing (dopri5 measured 1.4 to 3.7 times tol^(-1/5)
// on the simple and the chaotic double pendulum). 0 for closed forms.
double estimated_steps(const scene& sc, const panel_spec& p);
// The same for `trajectories` of `seconds` each at tolerance `tol` (the panel kinds' estimates).
double integration_work(const scene& sc, double trajectories, double seconds, double tol);

// Pixels a radian of angle moves on the scene's finest panel at its output size: an angle
// axis's pixels per radian, or a pendulum's bob (its panel spans 2.24 reaches across).
double pixels_per_radian(const scene& sc);

}  // namespace kyvadlo::scene
