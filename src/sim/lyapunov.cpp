#include "sim/lyapunov.hpp"

#include "core/error.hpp"
#include "sim/dual.hpp"
#include "sim/models.hpp"

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 on odeint's steppers
#endif
#include <boost/numeric/odeint.hpp>

#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace odeint = boost::numeric::odeint;

namespace {


using state8 = std::array<double, 8>;

// x' = f(x), delta' = J(x) delta, as one 8-dimensional system.
struct variational_rhs {
    double_rhs f;
    void operator()(const state8& y, state8& dy, double t) const {
        std::array<dual, 4> x, dx;
        for (int i = 0; i < 4; ++i) x[std::size_t(i)] = dual(y[std::size_t(i)], y[std::size_t(i) + 4]);
        f(x, dx, t);
        for (int i = 0; i < 4; ++i) {
            dy[std::size_t(i)] = dx[std::size_t(i)].v;
            dy[std::size_t(i) + 4] = dx[std::size_t(i)].d;
        }
    }
};

template <class State, class Sys>
void advance(Sys sys, State& x, double t0, double t1, double tol) {
    auto stepper = odeint::make_controlled(tol, tol, odeint::runge_kutta_dopri5<State>());
    odeint::integrate_adaptive(stepper, sys, x, t0, t1, std::min(1e-3, t1 - t0));
    for (double v : x)
        if (!std::isfinite(v)) throw numeric_error(fmt::format("lyapunov: the state became NaN before t = {} s", t1));
}

double norm4(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]); }

}  // namespace

lyapunov_result largest_lyapunov(const model& m, const initial_state& s, const lyapunov_options& o) {
    validate(m);
    validate(s);
    if (!m.is_double()) throw usage_error("the Lyapunov exponent is computed for the double pendulum");
    if (!(o.t_end > 0)) throw value_error("t-end", fmt::format("{}", o.t_end), "a duration > 0 s");
    if (!(o.renormalise > 0 && o.renormalise <= o.t_end))
        throw value_error("renormalise", fmt::format("{}", o.renormalise), "an interval in (0, t-end] s");
    const double_rhs f = make_double_rhs(m);
    lyapunov_result r;
    r.tol = o.tol;
    // Counted in double first: t-end / renormalise can be past any int.
    const double intervals = std::ceil(o.t_end / o.renormalise - 1e-9);
    if (!(intervals >= 1 && intervals <= max_renormalisations))
        throw value_error("renormalise", fmt::format("{}", o.renormalise),
                          fmt::format("an interval with at most {:g} of them in t-end", max_renormalisations));
    const int n = int(intervals);
    double sum = 0;
    if (o.how == lyapunov_method::variational) {
        state8 y{s.phi0, s.dphi0, s.gamma0, s.dgamma0, 1, 1, 1, 1};
        for (int i = 4; i < 8; ++i) y[std::size_t(i)] /= 2.0;  // a unit tangent vector
        for (int k = 0; k < n; ++k) {
            const double t0 = k * o.renormalise, t1 = std::min(o.t_end, (k + 1) * o.renormalise);
            advance(variational_rhs{f}, y, t0, t1, o.tol);
            const double g = norm4(&y[4]);
            sum += std::log(g);
            for (int i = 4; i < 8; ++i) y[std::size_t(i)] /= g;
            r.t.push_back(t1);
            r.running.push_back(sum / t1);
        }
    } else {
        state4 x{s.phi0, s.dphi0, s.gamma0, s.dgamma0};
        state4 y = x;
        for (int i = 0; i < 4; ++i) y[std::size_t(i)] += 0.5 * o.d0;  // |y - x| = d0
        for (int k = 0; k < n; ++k) {
            const double t0 = k * o.renormalise, t1 = std::min(o.t_end, (k + 1) * o.renormalise);
            advance(f, x, t0, t1, o.tol);
            advance(f, y, t0, t1, o.tol);
            double diff[4];
            for (int i = 0; i < 4; ++i) diff[i] = y[std::size_t(i)] - x[std::size_t(i)];
            const double d = norm4(diff);
            sum += std::log(d / o.d0);
            for (int i = 0; i < 4; ++i) y[std::size_t(i)] = x[std::size_t(i)] + o.d0 * diff[i] / d;
            r.t.push_back(t1);
            r.running.push_back(sum / t1);
        }
    }
    r.lambda_max = r.running.back();
    return r;
}

double predictability_horizon(double lambda, double tol, double display_limit) {
    if (!(lambda > 0)) return std::numeric_limits<double>::infinity();
    return std::log(display_limit / tol) / lambda;
}

}  // namespace kyvadlo::sim
