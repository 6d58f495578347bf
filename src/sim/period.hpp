// The period of the simple pendulum released from rest at amplitude phi0: exact, and the
// approximations of the thesis and of the literature, each as the ratio T / T0.
#pragma once

#include <span>
#include <string_view>

namespace kyvadlo::sim {

// Small-angle period T0 = 2 pi sqrt(l/g) (thesis 3.5), s.
double period_small_angle(double l, double g);

// Exact period T = T0 / AGM(1, cos(phi0/2)) (equivalent to thesis 4.6, T = 4 sqrt(l/g) K(k)),
// s. Accurate to rounding for every |phi0| < pi; throws value_error("phi0", ...) otherwise.
double period_exact(double phi0, double l, double g);

// How far period_exact may be off, s: its own rounding, and what the inputs' last bits may move it
// (phi0 by one unit in its last place either way, g/l by 1.5 units, as simulate's estimates
// take them). `bounded` is false where phi0 moved by its last bit reaches pi: the true period of
// the amplitude meant may then be any larger one.
struct period_error {
    double computation = 0, inputs = 0;
    bool bounded = true;
};
period_error period_error_of(double phi0, double l, double g);

// Exact T / T0 for release from rest at phi0, |phi0| < pi.
double period_ratio_exact(double phi0);

// The modulus of the release from rest at phi0 (|phi0| < pi): k = |sin(phi0/2)| and
// k' = cos(phi0/2), each evaluated directly; K = K(k), K' = K(k') and the nome
// q = exp(-pi K'/K). T = 4 sqrt(l/g) K. At phi0 = 0, K' is infinite and q = 0.
struct period_modulus {
    double k, kp, K, Kp, q;
};
period_modulus period_modulus_of(double phi0);

// Partial sum with n_terms terms of T/T0 = sum_n [(2n)! / (2^n n!)^2]^2 sin^(2n)(phi0/2).
double period_ratio_series(double phi0, int n_terms);

struct period_approximation {
    std::string_view name;    // key used on the command line and in JSON
    std::string_view label;   // short label for figures: "T_BR", "T_log", ...
    std::string_view source;  // where it comes from
    double (*ratio)(double phi0);  // T / T0 as a function of the amplitude, rad
};

// Every implemented approximation, the thesis's three first.
std::span<const period_approximation> period_approximations();

}  // namespace kyvadlo::sim
