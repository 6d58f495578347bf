#include "sim/crossings.hpp"

#include "core/error.hpp"
#include "sim/models.hpp"

#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace odeint = boost::numeric::odeint;

namespace {

template <class State, class Sys>
std::vector<double> crossings_of(Sys sys, const State& x0, double t_end, int index, double level,
                                 double tol) {
    if (index < 0 || index >= int(x0.size()))
        throw value_error("index", fmt::format("{}", index),
                          fmt::format("a state component 0..{}", x0.size() - 1));
    auto stepper = odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<State>());
    stepper.initialize(x0, 0.0, 1e-3);
    std::vector<double> out;
    State probe{};
    auto f = [&](double t) {
        stepper.calc_state(t, probe);
        return probe[std::size_t(index)] - level;
    };
    double f_old = x0[std::size_t(index)] - level;
    std::size_t steps = 0;
    while (stepper.current_time() < t_end) {
        const auto [t_old, t_new] = stepper.do_step(sys);
        if (++steps > 100'000'000)
            throw numeric_error("crossings: more than 1e8 steps");
        const double f_new = stepper.current_state()[std::size_t(index)] - level;
        if (!std::isfinite(f_new))
            throw numeric_error(fmt::format("crossings: the state became NaN at t = {} s", t_new));
        if (f_old < 0.0 && f_new >= 0.0) {
            double t_cross = t_new;
            if (f_new > 0.0) {
                std::uintmax_t iters = 100;
                const auto r = boost::math::tools::toms748_solve(
                    f, t_old, t_new, f_old, f_new,
                    boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 3),
                    iters);
                t_cross = 0.5 * (r.first + r.second);
            }
            if (t_cross <= t_end) out.push_back(t_cross);
        }
        f_old = f_new;
    }
    return out;
}

}  // namespace

std::vector<double> upward_crossings(const model& m, const initial_state& s, double t_end,
                                     int index, double level, double tol) {
    validate(m);
    validate(s);
    switch (m.kind) {
    case model_kind::linear:
    case model_kind::linear_damped:
        return crossings_of(make_linear_rhs(m), state2{s.phi0, s.dphi0}, t_end, index, level, tol);
    case model_kind::simple:
    case model_kind::damped:
        return crossings_of(make_pendulum_rhs(m), state2{s.phi0, s.dphi0}, t_end, index, level,
                            tol);
    case model_kind::double_pendulum:
        return crossings_of(make_double_rhs(m), state4{s.phi0, s.dphi0, s.gamma0, s.dgamma0},
                            t_end, index, level, tol);
    }
    return {};
}

double mean_spacing(const std::vector<double>& c) {
    if (c.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    return (c.back() - c.front()) / double(c.size() - 1);
}

}  // namespace kyvadlo::sim
