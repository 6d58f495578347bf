#include "sim/poincare.hpp"

#include "core/error.hpp"
#include "sim/crossings.hpp"
#include "sim/models.hpp"

#include <cmath>
#include <numbers>

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12 on odeint's steppers
#endif
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>

namespace kyvadlo::sim {

namespace odeint = boost::numeric::odeint;

bool section_start(const model& m, double energy, double gamma0, initial_state& out) {
    const double v = -(m.m1 + m.m2) * m.g * m.l1 - m.m2 * m.g * m.l2 * std::cos(gamma0);  // V(0, gamma0)
    const double kinetic = energy - v;
    if (!(kinetic > 0)) return false;
    out = {0.0, std::sqrt(2 * kinetic / ((m.m1 + m.m2) * m.l1 * m.l1)), gamma0, 0.0};
    return true;
}

std::vector<std::array<double, 2>> poincare_section(const model& m, const initial_state& s, double t_end, double tol) {
    validate(m);
    if (!m.is_double()) throw usage_error("Poincare sections are computed for the double pendulum");
    constexpr double pi = std::numbers::pi;
    const double_rhs sys = make_double_rhs(m);
    auto stepper = odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<state4>());
    stepper.initialize(state4{s.phi0, s.dphi0, s.gamma0, s.dgamma0}, 0.0, 1e-3);
    // phi is compared modulo 2 pi: a crossing of any 2 k pi from below counts.
    auto wrapped = [&](double phi) { return phi - 2 * pi * std::nearbyint(phi / (2 * pi)); };
    std::vector<std::array<double, 2>> out;
    state4 probe;
    double prev = wrapped(s.phi0);
    std::size_t steps = 0;
    while (stepper.current_time() < t_end) {
        const auto [t0, t1] = stepper.do_step(sys);
        if (++steps > 100'000'000) throw numeric_error("poincare: more than 1e8 steps");
        const state4& x = stepper.current_state();
        const double now = wrapped(x[0]);
        // A crossing of 0 from below within the step (not a jump across +-pi).
        if (prev < 0 && now >= 0 && x[1] > 0 && std::fabs(now - prev) < pi) {
            auto f = [&](double t) {
                stepper.calc_state(t, probe);
                return wrapped(probe[0]);
            };
            std::uintmax_t iters = 60;
            const auto r = boost::math::tools::toms748_solve(f, t0, t1, boost::math::tools::eps_tolerance<double>(45), iters);
            stepper.calc_state(0.5 * (r.first + r.second), probe);
            if (probe[1] > 0) out.push_back({wrapped(probe[2]), probe[3]});
        }
        prev = now;
    }
    return out;
}

}  // namespace kyvadlo::sim
