// Resonance curves of the driven models: the linear oscillator's exact steady-state amplitude and
// the driven pendulum's amplitude measured after its transient.
#pragma once

#include "sim/params.hpp"

namespace kyvadlo::sim {

// A / sqrt((w^2 - W^2)^2 + (c W)^2), w^2 = g/l: the amplitude of the linear-driven model's
// steady state (linear_driven.hpp) at the drive frequency W, with w^2 - W^2 formed as
// (w - W)(w + W) so that it keeps its digits at resonance.
double linear_steady_amplitude(const model& m, double omega_drive);

// The driven pendulum's (kind driven, whatever m's kind) amplitude at drive frequency W, from
// rest: the largest |phi| over `periods` drive periods after `transient` of them, sampled 128
// times a drive period by dop853 at `tol` (its dense output) and refined by the parabola through
// the largest sample and its neighbours. value_error for bad counts or a model out of range.
double measured_amplitude(const model& m, double omega_drive, int transient, int periods, double tol);

}  // namespace kyvadlo::sim
