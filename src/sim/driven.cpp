#include "sim/driven.hpp"

#include "core/error.hpp"
#include "sim/dual.hpp"
#include "sim/models.hpp"

// GCC 12 reports odeint's stepper copies as "maybe uninitialized" (as in integrate.cpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

void require_driven(const model& m) {
    if (!m.is_driven())
        throw value_error("model", std::string(to_string(m.kind)), "driven (a stroboscopic section needs a drive's period)");
}

// Drive periods as counts: at least `lo`, and few enough that n T stays a time the integration
// can reach (validate_options bounds the phase).
void require_count(std::string_view name, int v, int lo, int hi) {
    if (v < lo || v > hi) throw value_error(std::string(name), fmt::format("{}", v), fmt::format("an integer from {} to {}", lo, hi));
}

// The motion and its tangent {phi, dphi, dphi_tangent, ddphi_tangent}: the tangent's equation
// is the Jacobian of driven_rhs times it, taken exactly by one dual evaluation.
struct tangent_rhs {
    driven_rhs f;
    void operator()(const state4& x, state4& dx, double t) const {
        const std::array<dual, 2> y{dual(x[0], x[2]), dual(x[1], x[3])};
        std::array<dual, 2> dy{};
        f(y, dy, dual(t));
        dx = {dy[0].v, dy[1].v, dy[0].d, dy[1].d};
    }
};

}  // namespace

double wrap_angle(double phi) {
    double w = std::remainder(phi, two_pi);  // in [-pi, pi]
    if (w >= std::numbers::pi) w -= two_pi;
    return w;
}

namespace {
// The stroboscope's states, phi not wrapped.
std::vector<state2> unwrapped_stroboscope(const model& m, const initial_state& s, const stroboscope_options& o) {
    require_driven(m);
    validate(m, s);
    require_count("transient", o.transient, 0, 1'000'000);
    require_count("points", o.points, 1, 1'000'000);
    const double period = two_pi / m.omega_drive;
    std::vector<double> times(std::size_t(o.points));
    for (std::size_t k = 0; k < times.size(); ++k) times[k] = double(o.transient + int(k)) * period;
    const double step = o.step > 0.0 ? o.step : period / 256.0;
    return integrate(make_driven_rhs(m), state2{s.phi0, s.dphi0}, times, o.how, o.tol, step, o.max_steps).x;
}
}  // namespace

std::vector<state2> stroboscope(const model& m, const initial_state& s, const stroboscope_options& o) {
    auto x = unwrapped_stroboscope(m, s, o);
    for (auto& p : x) p[0] = wrap_angle(p[0]);
    return x;
}

double drift(const model& m, const initial_state& s, const stroboscope_options& o) {
    require_count("points", o.points, 2, 1'000'000);
    const auto x = unwrapped_stroboscope(m, s, o);
    return (x.back()[0] - x.front()[0]) / (two_pi * double(x.size() - 1));
}

void for_each_index(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failed;
    std::mutex failed_lock;
    auto work = [&] {
        for (std::size_t i; (i = next++) < n;) {
            try {
                f(i);
            } catch (...) {
                const std::lock_guard lock(failed_lock);
                if (!failed) failed = std::current_exception();
                next = n;
            }
        }
    };
    {
        std::vector<std::jthread> pool;
        for (int k = 1; k < threads; ++k) pool.emplace_back(work);
        work();
    }
    if (failed) std::rethrow_exception(failed);
}

double return_distance(std::span<const state2> points, int q) {
    double d = 0.0;
    for (std::size_t k = 0; k + std::size_t(q) < points.size(); ++k) {
        const state2& a = points[k];
        const state2& b = points[k + std::size_t(q)];
        d = std::fmax(d, std::fmax(std::fabs(wrap_angle(b[0] - a[0])), std::fabs(b[1] - a[1])));
    }
    return d;
}

int stroboscopic_period(std::span<const state2> points, int max_period, double tol) {
    if (max_period < 1 || points.size() < 2 * std::size_t(max_period))
        throw std::logic_error("stroboscopic_period: needs at least 2 max_period points");
    for (int q = 1; q <= max_period; ++q)
        if (return_distance(points, q) <= tol) return q;
    return 0;
}

driven_lyapunov_result driven_lyapunov(const model& m, const initial_state& s, int transient, int periods, double tol) {
    require_driven(m);
    validate(m, s);
    require_count("transient", transient, 0, 1'000'000);
    require_count("periods", periods, 2, 1'000'000);
    if (!(tol >= 1e-15 && tol <= 1e-3)) throw value_error("tol", fmt::format("{}", tol), "a tolerance in [1e-15, 1e-3]");
    namespace odeint = boost::numeric::odeint;
    const tangent_rhs sys{make_driven_rhs(m)};
    const double period = two_pi / m.omega_drive;
    // The tangent starts along (1, 1)/sqrt 2 (any direction with a part along the growing one).
    state4 x{s.phi0, s.dphi0, std::numbers::sqrt2 / 2, std::numbers::sqrt2 / 2};
    double dt = period / 64.0, sum = 0.0, half = 0.0;
    for (int n = 0; n < transient + periods; ++n) {
        // Each period from its own start time n T, so that no rounding of the time accumulates.
        auto stepper = odeint::make_controlled(tol, 0.0, odeint::runge_kutta_fehlberg78<state4>());
        const std::size_t steps = odeint::integrate_adaptive(stepper, sys, x, double(n) * period, double(n + 1) * period, dt);
        if (steps > 1'000'000 || !std::isfinite(x[0] + x[1] + x[2] + x[3]))
            throw numeric_error(fmt::format("driven lyapunov: the integration failed in drive period {}", n));
        const double norm = std::hypot(x[2], x[3]);
        x[2] /= norm;
        x[3] /= norm;
        if (n < transient) continue;
        sum += std::log(norm);
        if (n - transient + 1 == periods / 2) half = sum;
    }
    const int first = periods / 2;
    return {sum / (double(periods) * period), half / (double(first) * period),
            (sum - half) / (double(periods - first) * period)};
}

std::string_view to_string(drive_parameter p) {
    switch (p) {
    case drive_parameter::drive: return "drive";
    case drive_parameter::omega_drive: return "omega-drive";
    case drive_parameter::c: return "c";
    }
    return "?";
}

std::optional<drive_parameter> parse_drive_parameter(std::string_view name) {
    for (auto p : {drive_parameter::drive, drive_parameter::omega_drive, drive_parameter::c})
        if (to_string(p) == name) return p;
    return std::nullopt;
}

model with_parameter(const model& m, drive_parameter p, double value) {
    model out = m;
    switch (p) {
    case drive_parameter::drive: out.drive = value; break;
    case drive_parameter::omega_drive: out.omega_drive = value; break;
    case drive_parameter::c: out.c = value; break;
    }
    validate(out);
    return out;
}

std::vector<double> parameter_values(double from, double to, std::size_t n) {
    if (n < 2) throw std::logic_error("parameter_values: at least 2 values");
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = from + (to - from) * (double(i) / double(n - 1));
    v.back() = to;
    return v;
}

std::vector<std::vector<state2>> bifurcation_columns(const model& m, drive_parameter p, std::span<const double> values,
                                                     const initial_state& s, const stroboscope_options& o, int threads) {
    std::vector<std::vector<state2>> out(values.size());
    for_each_index(values.size(), threads, [&](std::size_t i) { out[i] = stroboscope(with_parameter(m, p, values[i]), s, o); });
    return out;
}

}  // namespace kyvadlo::sim
