// A drive whose amplitude is turned in steps, as a teacher turns the knob of a driven pendulum
// while it swings: the motion carries its state across each step, so that what it settles on
// after a step may depend on where it was before (hysteresis), not only on the new amplitude.
#pragma once

#include "sim/models.hpp"
#include "sim/params.hpp"

#include <span>
#include <vector>

namespace kyvadlo::sim {

// From the start of drive period `period` on (t = 2 pi period / W), the drive's amplitude is
// `drive` (1/s^2). A step falls on a whole drive period, so that the drive's phase goes on as
// before it and the stroboscope's times t = 2 pi n / W are those of every step.
struct drive_step {
    long period = 0;
    double drive = 0.0;
};

// Steps in order of their periods, each after the one before and after 0, amplitudes as the
// model's drive takes them (0 to 1e6 1/s^2); value_error naming "drive_steps" otherwise, or
// when the model is not driven.
void validate_drive_steps(const model& m, std::span<const drive_step> steps);

// The drive period time t lies in, floor(t W / 2 pi); a time that rounding put a hair below a
// period's start (a frame meant to fall on it) counts as in that period.
long drive_period_at(const model& m, double t);
// The amplitude during drive period n: the model's drive before the first step.
double drive_in_period(const model& m, std::span<const drive_step> steps, long n);
// The step in force during drive period n: 0 before the first step, k after the k-th.
std::size_t step_in_period(std::span<const drive_step> steps, long n);

// The states {phi, dphi} at `times` (ascending, >= 0) of the driven model `m` whose amplitude
// steps: each piece between two steps integrated by dop853 at `tol` (absolute, per step) from
// the state the piece before ended in. Dense output with free steps: the states do not depend on
// which other times are asked for, so a frame and a stroboscope point at one time agree.
std::vector<state2> stepped_drive_states(const model& m, std::span<const drive_step> steps, const state2& x0,
                                         std::span<const double> times, double tol, std::size_t max_steps = 100'000'000);

// The stroboscope of that motion: the states at t = 2 pi n / W for n = 0, ..., periods, phi not
// wrapped.
std::vector<state2> stepped_stroboscope(const model& m, std::span<const drive_step> steps, const state2& x0, long periods,
                                        double tol, std::size_t max_steps = 100'000'000);

}  // namespace kyvadlo::sim
