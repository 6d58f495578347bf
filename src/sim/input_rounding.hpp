// How far the rounding of a trajectory's inputs can move it. Every input (the start's angles and
// rates, and the parameters g, l, c or g, l1, l2, m1, m2) is known to its last bit at best: a
// decimal in a scene or on the command line rounds to the nearest double, and units and degrees
// round once more. Near the separatrix, over long runs and in chaos that moves the answer far
// more than the computation's own rounding, so the error estimates add it (simulate.hpp).
#pragma once

#include "sim/models.hpp"

#include <span>
#include <vector>

namespace kyvadlo::sim {

// The relative rounding assumed of each input that is not zero (an exact zero stays exact):
// one unit in the last place, twice a decimal's rounding, for the conversions on the way.
inline constexpr double input_rounding = 0x1p-52;

// The largest change over the samples of each component {phi, dphi, gamma, dgamma} and of the
// energy (energy(m, x)) when the inputs move by their rounding; the inputs' effects are summed.
struct input_spread {
    state4 component{};
    double energy = 0.0;
};

// A closed form's (linear, linear-damped and simple models), `x` its states at `times` as
// closed_form_fill gives them: the closed form evaluated again from each input moved by its
// rounding either way.
input_spread closed_form_spread(const model& m, const initial_state& s, std::span<const double> times,
                                const std::vector<state4>& x);
// The same with the closed form evaluated here (for states that came another way: an
// integration, or a sampler's truncated series).
input_spread closed_form_spread(const model& m, const initial_state& s, std::span<const double> times);

// An integrated motion's (any model): the largest over [0, the last time] (an envelope of what
// the samples may see) from the variational equations, the derivatives of the state by
// each input integrated beside the state (Jacobian-vector products by dual numbers, the
// parameters' by central differences of the equations), with a relative tolerance of 1e-6,
// which is plenty for an estimate of a damped or chaotic motion's (over thousands of periods
// of an undamped swing it lets the secular growth stall: there use the closed form's).
input_spread integrated_spread(const model& m, const initial_state& s, std::span<const double> times);

}  // namespace kyvadlo::sim
