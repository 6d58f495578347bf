#include "scene/panels/trail_samples.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::scene::panels {

namespace {

// The cubic Hermite interpolant of x0 (rate d0) at s = 0 and x1 (rate d1) at s = 1, over an
// interval of length h.
sim::state4 hermite(const sim::state4& x0, const sim::state4& d0, const sim::state4& x1, const sim::state4& d1, double h, double s) {
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    sim::state4 x{};
    for (std::size_t j = 0; j < 4; ++j) x[j] = h00 * x0[j] + h10 * h * d0[j] + h01 * x1[j] + h11 * h * d1[j];
    return x;
}

}  // namespace

std::vector<render::point> trail_points(const sim::motion_states::window& xs, std::size_t id, long long first, long long last,
                                        const std::vector<double>& times, const std::function<sim::state4(const sim::state4&)>& rate,
                                        const std::function<render::point(const sim::state4&)>& to_point, render::point px_per_unit) {
    std::vector<render::point> pts;
    if (last < first) return pts;
    sim::state4 x0 = xs(id, first), d0 = rate(x0);
    render::point p0 = to_point(x0);
    pts.push_back(p0);
    for (long long i = first + 1; i <= last; ++i) {
        const sim::state4 x1 = xs(id, i), d1 = rate(x1);
        const render::point p1 = to_point(x1);
        const double h = times[std::size_t(i)] - times[std::size_t(i - 1)];
        if (!(h > 0)) continue;  // a hold's repeated frames: one point
        // A chord cut into n pieces deviates about 1/n^2 as much as the whole one.
        const render::point mid = to_point(hermite(x0, d0, x1, d1, h, 0.5));
        const double dev = std::hypot(px_per_unit.x * (mid.x - 0.5 * (p0.x + p1.x)), px_per_unit.y * (mid.y - 0.5 * (p0.y + p1.y)));
        const int n = std::clamp(int(std::ceil(std::sqrt(dev / 0.25))), 1, max_trail_pieces);
        for (int j = 1; j < n; ++j) pts.push_back(to_point(hermite(x0, d0, x1, d1, h, double(j) / n)));
        pts.push_back(p1);
        x0 = x1, d0 = d1, p0 = p1;
    }
    return pts;
}

sim::state4 angle_rates(const sim::model& m, const sim::state4& x) {
    return m.is_double() ? sim::state4{x[1], 0, x[3], 0} : sim::state4{x[1], 0, 0, 0};
}

sim::state4 phase_rates(const sim::model& m, const sim::state4& x) {
    // A driven motion's v' depends on t too, which a state does not hold: v is interpolated linearly.
    if (m.is_driven()) return angle_rates(m, x);
    sim::state2 s{x[0], x[1]}, d{};
    if (m.kind == sim::model_kind::linear || m.kind == sim::model_kind::linear_damped) sim::make_linear_rhs(m)(s, d, 0.0);
    else sim::make_pendulum_rhs(m)(s, d, 0.0);
    return {d[0], d[1], 0, 0};
}

}  // namespace kyvadlo::scene::panels
