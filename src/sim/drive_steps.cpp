#include "sim/drive_steps.hpp"

#include "core/error.hpp"
#include "sim/integrate.hpp"
#include "sim/models.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::sim {

void validate_drive_steps(const model& m, std::span<const drive_step> steps) {
    if (!m.is_driven() && !steps.empty())
        throw value_error("drive_steps", std::string(to_string(m.kind)), "a driven model (kind = \"driven\" or \"linear-driven\")");
    long before = 0;
    for (const auto& s : steps) {
        if (s.period <= before || s.period > 1'000'000)
            throw value_error("drive_steps", fmt::format("{}", s.period),
                              fmt::format("a drive period after {} (and at most 1000000): steps in order, the first after 0", before));
        if (!(s.drive >= 0.0 && s.drive <= 1e6)) throw value_error("drive_steps", fmt::format("{:g}", s.drive), "0 to 1e6 1/s²");
        before = s.period;
    }
}

long drive_period_at(const model& m, double t) { return long(std::floor(t * m.omega_drive / (2.0 * std::numbers::pi) + 1e-9)); }

std::size_t step_in_period(std::span<const drive_step> steps, long n) {
    return std::size_t(std::upper_bound(steps.begin(), steps.end(), n, [](long v, const drive_step& s) { return v < s.period; }) -
                       steps.begin());
}

double drive_in_period(const model& m, std::span<const drive_step> steps, long n) {
    const std::size_t k = step_in_period(steps, n);
    return k == 0 ? m.drive : steps[k - 1].drive;
}

std::vector<state2> stepped_drive_states(const model& m, std::span<const drive_step> steps, const state2& x0,
                                         std::span<const double> times, double tol, std::size_t max_steps) {
    validate_drive_steps(m, steps);
    const double period = 2.0 * std::numbers::pi / m.omega_drive;
    std::vector<state2> out(times.size());
    state2 x = x0;
    std::size_t i = 0;  // the next time to fill
    for (std::size_t k = 0; k <= steps.size() && i < times.size(); ++k) {
        // Piece k runs from its step's period to the next step's. Its clock starts at a whole
        // drive period, where cos(W t + psi) takes its values again: the model's phase stays.
        const double t0 = k == 0 ? 0.0 : double(steps[k - 1].period) * period;
        const bool last = k == steps.size();
        const double t1 = last ? std::numeric_limits<double>::infinity() : double(steps[k].period) * period;
        model piece = m;
        piece.drive = k == 0 ? m.drive : steps[k - 1].drive;
        std::vector<double> local;
        const std::size_t first = i;
        for (; i < times.size() && times[i] < t1; ++i) local.push_back(std::max(0.0, times[i] - t0));
        if (!last) local.push_back(t1 - t0);  // where the next piece starts
        const auto r = integrate(make_driven_rhs(piece), x, local, method::dop853, tol, period / 256.0, max_steps).x;
        std::copy_n(r.begin(), i - first, out.begin() + std::ptrdiff_t(first));
        x = r.back();
    }
    return out;
}

std::vector<state2> stepped_stroboscope(const model& m, std::span<const drive_step> steps, const state2& x0, long periods,
                                        double tol, std::size_t max_steps) {
    const double period = 2.0 * std::numbers::pi / m.omega_drive;
    std::vector<double> times(std::size_t(periods + 1));
    for (std::size_t n = 0; n < times.size(); ++n) times[n] = double(n) * period;
    return stepped_drive_states(m, steps, x0, times, tol, max_steps);
}

}  // namespace kyvadlo::sim
