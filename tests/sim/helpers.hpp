// Shared helpers of the simulation tests.
#pragma once

#include "core/error.hpp"
#include "sim/exact_simple.hpp"
#include "sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace kyvadlo::test {

// Baker and Gollub, Chaotic Dynamics (2nd ed., 1996), ch. 3: w = 1 (l = g), damping q = 2
// (c = 1/q), drive frequency w_D = 2/3; the drive's amplitude `a`.
inline sim::model baker_gollub(double a) {
    sim::model m;
    m.kind = sim::model_kind::driven;
    m.l = m.g = 9.8;
    m.c = 0.5;
    m.omega_drive = 2.0 / 3.0;
    m.drive = a;
    return m;
}

// The largest difference of the angle between equally spaced samples stepped from one to the
// next and each evaluated by itself, and the largest angle (at least 1), over `ts`.
struct stepped_difference {
    double worst = 0, scale = 1;
};
inline stepped_difference stepped_vs_direct(const sim::simple_exact& ex, const std::vector<double>& ts) {
    const auto stepped = ex.at(std::span<const double>(ts));
    stepped_difference d;
    for (std::size_t i = 0; i < ts.size(); ++i) {
        const auto x = ex.at(ts[i]);
        d.worst = std::max(d.worst, std::fabs(stepped[i][0] - x[0]));
        d.scale = std::max(d.scale, std::fabs(x[0]));
    }
    return d;
}

inline constexpr double deg = std::numbers::pi / 180.0;
inline constexpr double pi = std::numbers::pi;

inline sim::model single(sim::model_kind k, double c = 0.0, double l = 1.0, double g = 9.8) {
    sim::model m;
    m.kind = k;
    m.c = c;
    m.l = l;
    m.g = g;
    return m;
}

inline sim::model double_pendulum(double m1 = 1, double m2 = 1, double l1 = 1, double l2 = 1) {
    sim::model m;
    m.kind = sim::model_kind::double_pendulum;
    m.m1 = m1;
    m.m2 = m2;
    m.l1 = l1;
    m.l2 = l2;
    return m;
}

inline sim::trajectory run(const sim::model& m, const sim::initial_state& s, double t_end,
                           std::size_t n, sim::method how, double tol = 1e-10, double step = 0.0,
                           bool estimate = true) {
    sim::integrate_options o;
    o.how = how;
    o.tol = tol;
    o.step = step;
    o.estimate_error = estimate;
    return sim::simulate(m, s, sim::sample_times(t_end, n), o);
}

// Largest difference of the angles (phi, and gamma for the double pendulum).
inline double max_angle_diff(const std::vector<sim::state4>& a, const std::vector<sim::state4>& b) {
    double e = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        e = std::fmax(e, std::fabs(a[i][0] - b[i][0]));
        e = std::fmax(e, std::fabs(a[i][2] - b[i][2]));
    }
    return e;
}

inline std::vector<sim::state4> reference(const sim::model& m, const sim::initial_state& s,
                                          double t_end, std::size_t n) {
    return sim::integrate_reference(m, {s.phi0, s.dphi0, s.gamma0, s.dgamma0},
                                    sim::sample_times(t_end, n));
}

}  // namespace kyvadlo::test
