#include "sim/resonance.hpp"

#include "core/error.hpp"
#include "sim/simulate.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

namespace kyvadlo::sim {

double linear_steady_amplitude(const model& m, double omega_drive) {
    const double w = m.omega();
    return m.drive / std::hypot((w - omega_drive) * (w + omega_drive), m.c * omega_drive);
}

double measured_amplitude(const model& m_in, double omega_drive, int transient, int periods, double tol) {
    if (transient < 0) throw value_error("transient", fmt::format("{}", transient), "0 or more drive periods");
    if (periods < 1) throw value_error("periods", fmt::format("{}", periods), "1 or more drive periods");
    model m = m_in;
    m.kind = model_kind::driven;
    m.omega_drive = omega_drive;
    constexpr int per_period = 128;
    const double period = 2.0 * std::numbers::pi / omega_drive;
    const std::size_t n = std::size_t(periods) * per_period + 1;
    std::vector<double> times(n);
    // Each time from its index, so that none drifts by accumulated rounding.
    for (std::size_t i = 0; i < n; ++i) times[i] = period * (double(transient) + double(i) / per_period);
    integrate_options o;
    o.how = method::dop853;
    o.tol = tol;
    o.estimate_error = false;
    const auto tr = simulate(m, {0.0, 0.0}, times, o);
    std::size_t top = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (std::fabs(tr.x[i][0]) > std::fabs(tr.x[top][0])) top = i;
    const double y1 = std::fabs(tr.x[top][0]);
    if (top == 0 || top + 1 == n) return y1;
    // The vertex of the parabola through the three samples around the largest.
    const double y0 = std::fabs(tr.x[top - 1][0]), y2 = std::fabs(tr.x[top + 1][0]);
    const double curv = y0 - 2.0 * y1 + y2;
    if (!(curv < 0.0)) return y1;
    const double p = 0.5 * (y0 - y2) / curv;
    return y1 - 0.25 * (y0 - y2) * p;
}

}  // namespace kyvadlo::sim
