// Closed-form solution of the linear models phi'' + c phi' + w^2 phi = 0 for every c >= 0.
#pragma once

#include "sim/models.hpp"

namespace kyvadlo::sim {

// State {phi, dphi} at time t from {phi0, v0} at t = 0.
//
// With a = c/2 and d = a^2 - w^2 the solution is
//   phi = e^{-a t} [phi0 C(t) + (v0 + a phi0) S(t)],  v = e^{-a t} [v0 C(t) - (w^2 phi0 + a v0) S(t)]
// where C = cosh(sqrt(d) t), S = sinh(sqrt(d) t)/sqrt(d) (cos/sin for d < 0, C = 1, S = t at
// d = 0). C and S are entire functions of z = d t^2; for |z| <= 1 they are summed as power
// series in z, so the solution is smooth and accurate through critical damping c = 2w. d is
// formed as (a - w)(a + w). Over-damped with |z| > 1 uses the two real modes
// e^{l1 t}, e^{l2 t} with l1 = -w^2 / (a + sqrt(d)) formed without cancellation.
// w2 = g/l as the equations of motion use it.
state2 linear_exact(double w2, double c, double phi0, double v0, double t);

// The flow of a linear system x' = J x for a real 2x2 matrix J = {j00, j01, j10, j11}:
// e^{J t} x0 = e^{tau t} [C(t) x0 + S(t) (J - tau I) x0], tau = tr J / 2, with C, S as above
// for d = tau^2 - det J. Used for the portraits of a model linearised about an equilibrium.
state2 linear_flow(const std::array<double, 4>& J, const state2& x0, double t);

}  // namespace kyvadlo::sim
