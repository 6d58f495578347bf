// Closed-form solution of the linear driven oscillator phi'' + c phi' + w^2 phi = A cos(W t + psi)
// (the linear-driven model), transient and steady state in one expression that stays accurate
// through resonance (c -> 0, W -> w) and through critical damping (docs/numerics.md).
#pragma once

#include "sim/models.hpp"

#include <span>

namespace kyvadlo::sim {

struct linear_drive {
    double w2 = 1.0;   // w^2 = g/l, 1/s^2
    double c = 0.0;    // damping, 1/s
    double a = 0.0;    // the drive's amplitude A, 1/s^2
    double wd = 1.0;   // its angular frequency W, rad/s
    double psi = 0.0;  // its phase at t = 0, rad
};
linear_drive make_linear_drive(const model& m);

// State {phi, dphi} at time t from {phi0, v0} at t = 0: the free motion (linear_exact) plus
// Re(A e^{i psi} y(t)), y the motion from rest under e^{iWt}, which is the second divided
// difference of s -> e^{st} at the characteristic roots l1, l2 and iW. That divided difference is
// the corner entry of the exponential of t [[l1, 1, 0], [0, l2, 1], [0, 0, iW]] (Opitz), taken
// by scaling and squaring in long double: coinciding nodes (resonance, critical damping) are no
// special case and nothing cancels as they meet.
state2 linear_driven_exact(const linear_drive& p, double phi0, double v0, double t);

// States {phi, dphi, drive's work, damping's loss} at ascending times >= 0: the work
// int A cos(W t + psi) phi' dt and the loss int c phi'^2 dt from 0, by 8-point Gauss-Legendre
// quadrature of the closed form on pieces short against the motion's fastest rate.
void linear_driven_fill(const linear_drive& p, double phi0, double v0, std::span<const double> times,
                        std::span<state4> out);

}  // namespace kyvadlo::sim
