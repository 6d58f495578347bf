// A forward-mode dual number: a value and its derivative along one direction, so that
// f(x + eps d) = f(x) + eps J(x) d for the equations of motion (exact Jacobian-vector products).
#pragma once

#include <cmath>

namespace kyvadlo::sim {

struct dual {
    double v = 0.0, d = 0.0;
    dual() = default;
    dual(double value) : v(value) {}  // NOLINT: implicit, the equations' constants enter as duals
    dual(double value, double deriv) : v(value), d(deriv) {}
};

inline dual operator+(dual a, dual b) { return {a.v + b.v, a.d + b.d}; }
inline dual operator-(dual a, dual b) { return {a.v - b.v, a.d - b.d}; }
inline dual operator-(dual a) { return {-a.v, -a.d}; }
inline dual operator*(dual a, dual b) { return {a.v * b.v, a.d * b.v + a.v * b.d}; }
inline dual operator/(dual a, dual b) { return {a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)}; }
inline dual sin(dual a) { return {std::sin(a.v), a.d * std::cos(a.v)}; }
inline dual cos(dual a) { return {std::cos(a.v), -a.d * std::sin(a.v)}; }

}  // namespace kyvadlo::sim
