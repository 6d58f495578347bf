// Equilibria of each model, the Jacobian of the equations at each (exact, by forward-mode
// automatic differentiation of the same right-hand sides that are integrated), its
// eigenvalues and the resulting classification.
#pragma once

#include "sim/params.hpp"

#include <complex>
#include <string>
#include <vector>

namespace kyvadlo::sim {

struct equilibrium {
    std::string name;                          // "bottom", "top", "down-up", ...
    std::vector<double> state;                 // {phi, dphi} or {phi, dphi, gamma, dgamma}
    std::vector<std::vector<double>> jacobian; // d(dx/dt)/dx at the state
    std::vector<std::complex<double>> eigenvalues;
    std::string type;       // centre, saddle, stable focus, stable node, degenerate node, ...
    bool stable = false;    // Lyapunov stable
    std::string note;       // why, where linearisation alone does not decide
};

// The equilibria within one period of the angles (they repeat every 2 pi).
std::vector<equilibrium> equilibria(const model& m);

}  // namespace kyvadlo::sim
