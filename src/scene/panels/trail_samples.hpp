// A trail's points between frames: the motion followed within each frame interval, finely
// enough that the trail shows no straight pieces at the output size.
#pragma once

#include "render/figure.hpp"
#include "sim/models.hpp"
#include "sim/motion_states.hpp"

#include <functional>
#include <vector>

namespace kyvadlo::scene::panels {

// At most this many pieces a frame interval.
inline constexpr int max_trail_pieces = 16;

// The points of motion `id` over frames [first, last] at `times`, each interval followed along the
// cubic Hermite interpolant of the state between its two frames (from the frames' values and
// rates, `rate(x)`) and mapped to the page by `to_point`; an interval is cut into as many pieces
// (at most max_trail_pieces) as keep a chord within a quarter of a pixel of the interpolant, the
// deviation measured at the interval's middle, `px_per_unit` pixels to a unit of `to_point`'s
// x and y. Frames at one time (a hold) give one point.
std::vector<render::point> trail_points(const sim::motion_states::window& xs, std::size_t id, long long first, long long last,
                                        const std::vector<double>& times, const std::function<sim::state4(const sim::state4&)>& rate,
                                        const std::function<render::point(const sim::state4&)>& to_point, render::point px_per_unit);

// The rates of a state of `m` that the interpolant of its angles needs: the angular velocities
// for the angles (the rest of the state is left to linear interpolation), and for a single
// pendulum's phase point (φ, v) also v's rate from the equation of motion (not a driven one's,
// whose rate depends on t).
sim::state4 angle_rates(const sim::model& m, const sim::state4& x);
sim::state4 phase_rates(const sim::model& m, const sim::state4& x);

}  // namespace kyvadlo::scene::panels
