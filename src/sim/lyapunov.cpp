#include "sim/lyapunov.hpp"

#include "core/error.hpp"
#include "sim/dual.hpp"
#include "sim/free_steps.hpp"
#include "sim/models.hpp"
#include "sim/sim_log.hpp"


#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

namespace kyvadlo::sim {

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

// The state at t1 of a run restarted at (x, t0), trying its last step size first.
template <class Run> typename Run::state restart(Run& run, const typename Run::state& x, double t0, double t1) {
    run.start(x, t0, std::min(run.steps() ? run.step_size() : first_step, t1 - t0));
    return run.advance_to(t1);
}

double norm4(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]); }

}  // namespace

lyapunov_result largest_lyapunov(const model& m, const initial_state& s, const lyapunov_options& o) {
    validate(m, s);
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
    const method how = search_method(m, o.tol);
    chaotic_run_log log(how, o.tol, o.how == lyapunov_method::variational ? 1 : 2);
    const std::size_t max_steps = integrate_options{}.max_steps;
    if (o.how == lyapunov_method::variational) {
        with_free_steps<8>(how, variational_rhs{f}, o.tol, max_steps, [&](auto& run) {
            state8 y{s.phi0, s.dphi0, s.gamma0, s.dgamma0, 1, 1, 1, 1};
            for (int i = 4; i < 8; ++i) y[std::size_t(i)] /= 2.0;  // a unit tangent vector
            for (int k = 0; k < n; ++k) {
                const double t0 = k * o.renormalise, t1 = std::min(o.t_end, (k + 1) * o.renormalise);
                y = restart(run, y, t0, t1);  // the tangent vector renormalised: a new start
                const double g = norm4(&y[4]);
                sum += std::log(g);
                for (int i = 4; i < 8; ++i) y[std::size_t(i)] /= g;
                r.t.push_back(t1);
                r.running.push_back(sum / t1);
            }
        });
    } else {
        with_free_steps<4>(how, f, o.tol, max_steps, [&](auto& reference) {
            with_free_steps<4>(how, f, o.tol, max_steps, [&](auto& nearby) {
                const state4 x0{s.phi0, s.dphi0, s.gamma0, s.dgamma0};
                state4 y = x0;
                for (int i = 0; i < 4; ++i) y[std::size_t(i)] += 0.5 * o.d0;  // |y - x| = d0
                reference.start(x0, 0.0);  // one run throughout: only the nearby one is moved
                for (int k = 0; k < n; ++k) {
                    const double t0 = k * o.renormalise, t1 = std::min(o.t_end, (k + 1) * o.renormalise);
                    const state4 x = reference.advance_to(t1);
                    y = restart(nearby, y, t0, t1);
                    double diff[4];
                    for (int i = 0; i < 4; ++i) diff[i] = y[std::size_t(i)] - x[std::size_t(i)];
                    const double d = norm4(diff);
                    sum += std::log(d / o.d0);
                    for (int i = 0; i < 4; ++i) y[std::size_t(i)] = x[std::size_t(i)] + o.d0 * diff[i] / d;
                    r.t.push_back(t1);
                    r.running.push_back(sum / t1);
                }
            });
        });
    }
    r.lambda_max = r.running.back();
    return r;
}

double lyapunov_companion_tol(double tol) { return tol * 100 <= 1e-3 ? tol * 100 : tol / 100; }

lyapunov_estimate largest_lyapunov_with_uncertainty(const model& m, const initial_state& s, const lyapunov_options& o) {
    lyapunov_estimate e;
    e.main = largest_lyapunov(m, s, o);
    lyapunov_options c = o;
    c.tol = lyapunov_companion_tol(o.tol);
    e.companion_tol = c.tol;
    initial_state moved_phi = s, moved_gamma = s;
    moved_phi.phi0 += e.nudge;
    moved_gamma.gamma0 += e.nudge;
    for (const auto& start : {s, moved_phi, moved_gamma}) {
        const double lambda = largest_lyapunov(m, start, c).lambda_max;
        e.companions.push_back(lambda);
        e.companion_spread = std::max(e.companion_spread, std::fabs(lambda - e.main.lambda_max));
    }
    // Batch means: the running sum of logarithms is running * t; each batch's exponent is its
    // growth over its own stretch.
    const auto& t = e.main.t;
    const std::size_t n = t.size();
    e.batches = int(std::min<std::size_t>(10, n));
    if (e.batches >= 2) {
        std::vector<double> lambda(std::size_t(e.batches));
        double s0 = 0, t0 = 0, mean = 0;
        for (std::size_t b = 0; b < lambda.size(); ++b) {
            const std::size_t last = (b + 1) * n / lambda.size() - 1;
            const double s1 = e.main.running[last] * t[last];
            lambda[b] = (s1 - s0) / (t[last] - t0);
            mean += lambda[b] / double(lambda.size());
            s0 = s1;
            t0 = t[last];
        }
        double var = 0;
        for (double l : lambda) var += (l - mean) * (l - mean) / double(lambda.size() - 1);
        e.batch_error = std::sqrt(var / double(lambda.size()));
    }
    e.uncertainty = std::max(e.companion_spread, e.batch_error);
    e.basis = fmt::format("the larger of the largest difference from 3 companion runs at tol {:g} (the same start, and phi0, gamma0 each "
                          "moved by {:g} rad), {:.2g}, and the standard error of the time average from {} batch means, {:.2g}",
                          c.tol, e.nudge, e.companion_spread, e.batches, e.batch_error);
    return e;
}

double predictability_horizon(double lambda, double tol, double display_limit) {
    if (!(lambda > 0)) return std::numeric_limits<double>::infinity();
    return std::log(display_limit / tol) / lambda;
}

}  // namespace kyvadlo::sim
