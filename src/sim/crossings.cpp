#include "sim/crossings.hpp"

#include "core/error.hpp"
#include "sim/free_steps.hpp"
#include "sim/models.hpp"

#include <boost/math/tools/roots.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace {

template <class State, class Sys>
std::vector<double> crossings_of(const model& m, Sys sys, const State& x0, double t_end, int index, double level,
                                 double tol) {
    if (index < 0 || index >= int(x0.size()))
        throw value_error("index", fmt::format("{}", index),
                          fmt::format("a state component 0..{}", x0.size() - 1));
    const auto k = std::size_t(index);
    return with_free_steps<std::tuple_size_v<State>>(search_method(m, tol), sys, tol, integrate_options{}.max_steps, [&](auto& run) {
        run.start(x0, 0.0);
        std::vector<double> out;
        auto f = [&](double t) { return run.at(t)[k] - level; };
        double f_old = x0[k] - level;
        while (run.time() < t_end) {
            run.step();
            const double f_new = run.current()[k] - level;
            if (f_old < 0.0 && f_new >= 0.0) {
                double t_cross = run.time();
                if (f_new > 0.0) {
                    std::uintmax_t iters = 100;
                    const auto r = boost::math::tools::toms748_solve(
                        f, run.previous_time(), run.time(), f_old, f_new,
                        boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 3), iters);
                    t_cross = 0.5 * (r.first + r.second);
                }
                if (t_cross <= t_end) out.push_back(t_cross);
            }
            f_old = f_new;
        }
        return out;
    });
}

}  // namespace

std::vector<double> upward_crossings(const model& m, const initial_state& s, double t_end,
                                     int index, double level, double tol) {
    validate(m, s);
    switch (m.kind) {
    case model_kind::linear:
    case model_kind::linear_damped:
        return crossings_of(m, make_linear_rhs(m), state2{s.phi0, s.dphi0}, t_end, index, level, tol);
    case model_kind::simple:
    case model_kind::damped:
        return crossings_of(m, make_pendulum_rhs(m), state2{s.phi0, s.dphi0}, t_end, index, level,
                            tol);
    case model_kind::double_pendulum:
        return crossings_of(m, make_double_rhs(m), state4{s.phi0, s.dphi0, s.gamma0, s.dgamma0},
                            t_end, index, level, tol);
    case model_kind::driven:
    case model_kind::linear_driven:
        throw value_error("model", std::string(to_string(m.kind)), "a model without a drive: a driven motion's crossings follow the drive, not a period of its own");
    }
    return {};
}

double mean_spacing(const std::vector<double>& c) {
    if (c.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    return (c.back() - c.front()) / double(c.size() - 1);
}

}  // namespace kyvadlo::sim
