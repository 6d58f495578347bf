// The equations of motion as Boost.Odeint System functors, and each model's energy.
// State layout: single pendulum {phi, dphi}; double pendulum {phi, dphi, gamma, dgamma}.
// The functors are templates on the state type so that the same equations serve double,
// long double (high-precision references) and dual numbers (exact Jacobians).
#pragma once

#include "sim/params.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace kyvadlo::sim {

using state2 = std::array<double, 2>;
using state4 = std::array<double, 4>;

// Counts right-hand-side evaluations when a counter is attached (odeint copies systems, so
// the count lives outside the functor).
struct rhs_counter {
    std::size_t* count = nullptr;
    void tick() const {
        if (count) ++*count;
    }
};

// phi'' = -w^2 phi - c phi'   (linear; c = 0 gives the undamped linear model)
struct linear_rhs : rhs_counter {
    double w2 = 1.0, c = 0.0;
    template <class S, class T> void operator()(const S& x, S& dx, T /*t*/) const {
        using V = typename S::value_type;
        tick();
        dx[0] = x[1];
        dx[1] = -V(w2) * x[0] - V(c) * x[1];
    }
    // d(dx)/dx, row-major {d dx0/d x0, d dx0/d x1, d dx1/d x0, d dx1/d x1} (rosenbrock4).
    std::array<double, 4> jacobian(const state2&) const { return {0.0, 1.0, -w2, -c}; }
};

// phi'' = -w^2 sin phi - c phi'   (nonlinear; c = 0 gives the simple pendulum)
struct pendulum_rhs : rhs_counter {
    double w2 = 1.0, c = 0.0;
    template <class S, class T> void operator()(const S& x, S& dx, T /*t*/) const {
        using V = typename S::value_type;
        using std::sin;
        tick();
        dx[0] = x[1];
        dx[1] = -V(w2) * sin(x[0]) - V(c) * x[1];
    }
    std::array<double, 4> jacobian(const state2& x) const { return {0.0, 1.0, -w2 * std::cos(x[0]), -c}; }
};

// phi'' = -w^2 sin phi - c phi' + A cos(W t + psi)   (the driven damped pendulum). With four
// components the state also carries the drive's work W_d' = A cos(W t + psi) phi' and the
// energy the damping took, D' = c phi'^2 (per m l^2), so that E(t) - E(0) = W_d - D checks the
// integration; with two, only phi and phi'.
struct driven_rhs : rhs_counter {
    double w2 = 1.0, c = 0.0, a = 0.0, wd = 1.0, psi = 0.0;
    bool linear = false;  // w^2 phi for w^2 sin phi: the linear-driven model
    template <class S, class T> void operator()(const S& x, S& dx, T t) const {
        using V = typename S::value_type;
        using std::cos;
        using std::sin;
        tick();
        const V force = V(a) * cos(V(wd) * V(t) + V(psi));
        dx[0] = x[1];
        dx[1] = -V(w2) * (linear ? V(x[0]) : V(sin(x[0]))) - V(c) * x[1] + force;
        if constexpr (std::tuple_size_v<S> == 4) {
            dx[2] = force * x[1];
            dx[3] = V(c) * x[1] * x[1];
        }
    }
};

// The double pendulum, equations (5.17) of the thesis (y axis down, angles from the
// downward vertical), with D = 2 m1 + m2 - m2 cos(2 gamma - 2 phi).
struct double_rhs : rhs_counter {
    double m1 = 1.0, m2 = 1.0, l1 = 1.0, l2 = 1.0, g = 9.8;
    template <class S, class T> void operator()(const S& x, S& dx, T /*t*/) const {
        using V = typename S::value_type;
        using std::cos;
        using std::sin;
        tick();
        const V phi = x[0], dphi = x[1], gam = x[2], dgam = x[3];
        const V M1(m1), M2(m2), L1(l1), L2(l2), G(g);
        const V d = gam - phi;
        // Two angles' sines and cosines (one sincos each) give the rest:
        // D = 2 m1 + m2 - m2 cos 2d = 2 (m1 + m2 sin^2 d), and
        // sin(2 gamma - phi) = sin(2d + phi) = 2 sd cd cos phi + (1 - 2 sd^2) sin phi.
        const V sd = sin(d), cd = cos(d), sp = sin(phi), cp = cos(phi);
        const V den = V(2) * (M1 + M2 * sd * sd);
        const V s2g = V(2) * sd * cd * cp + (V(1) - V(2) * sd * sd) * sp;
        dx[0] = dphi;
        dx[1] = -(G * (V(2) * M1 + M2) * sp - G * M2 * s2g -
                  V(2) * M2 * sd * (L1 * dphi * dphi * cd + L2 * dgam * dgam)) /
                (L1 * den);
        dx[2] = dgam;
        dx[3] = -(V(2) * sd * ((M1 + M2) * (G * cp + L1 * dphi * dphi) +
                               L2 * M2 * dgam * dgam * cd)) /
                (L2 * den);
    }
};

// The right-hand sides for a model's parameters.
inline linear_rhs make_linear_rhs(const model& m) {
    linear_rhs r;
    r.w2 = m.g / m.l;
    r.c = m.c;
    return r;
}
inline pendulum_rhs make_pendulum_rhs(const model& m) {
    pendulum_rhs r;
    r.w2 = m.g / m.l;
    r.c = m.c;
    return r;
}
inline driven_rhs make_driven_rhs(const model& m) {
    driven_rhs r;
    r.w2 = m.g / m.l;
    r.c = m.c;
    r.a = m.drive;
    r.wd = m.omega_drive;
    r.psi = m.drive_phase;
    r.linear = m.kind == model_kind::linear_driven;
    return r;
}
inline double_rhs make_double_rhs(const model& m) {
    double_rhs r;
    // The accelerations depend on the masses' ratio and on g and the lengths through their
    // ratios only: masses, and g with the lengths, are each scaled by one power of two (exact) to
    // the larger's order 1, so that no product, nor the square of the denominator l1 D that the
    // Jacobian's derivative forms, overflows or underflows.
    const int em = std::ilogb(std::fmax(m.m1, m.m2)), el = std::ilogb(std::fmax(m.l1, m.l2));
    r.m1 = std::ldexp(m.m1, -em);
    r.m2 = std::ldexp(m.m2, -em);
    r.l1 = std::ldexp(m.l1, -el);
    r.l2 = std::ldexp(m.l2, -el);
    r.g = std::ldexp(m.g, -el);
    return r;
}

// Energy of a state.
// - simple, damped: the thesis's first integral H = v^2/2 - w^2 cos phi (4.2), in 1/s^2
//   (energy per m l^2).
// - linear, linear-damped: its quadratic counterpart v^2/2 + w^2 phi^2/2 - w^2, the
//   second-order Taylor form of H, so both agree near the bottom; in 1/s^2.
// - linear-driven: as for the linear models; the same balance as driven.
// - driven: H as for damped, v^2/2 - w^2 cos phi; not conserved: its change is the drive's
//   work less the damping's loss (driven_rhs).
// - double: the mechanical energy E = T + V in joules, V = -(m1+m2) g l1 cos phi - m2 g l2 cos gamma.
double energy(const model& m, const state4& x);
// energy(m, x) − energy(m, rest at the bottom), its smallest value (φ = γ = 0, at rest): zero
// there and positive elsewhere, so a decaying energy can be drawn on a log axis. Written with
// 1 − cos φ = 2 sin²(φ/2), so that it keeps its relative precision near the bottom where the
// difference of the two energies would be rounding.
double energy_above_minimum(const model& m, const state4& x);

}  // namespace kyvadlo::sim
