#include "sim/poincare.hpp"

#include "core/error.hpp"
#include "sim/crossings.hpp"
#include "sim/free_steps.hpp"
#include "sim/models.hpp"
#include "sim/sim_log.hpp"

#include <cmath>
#include <numbers>

#include <boost/math/tools/roots.hpp>

namespace kyvadlo::sim {

bool section_start(const model& m, double energy, double gamma0, initial_state& out) {
    const double v = -(m.m1 + m.m2) * m.g * m.l1 - m.m2 * m.g * m.l2 * std::cos(gamma0);  // V(0, gamma0)
    const double kinetic = energy - v;
    if (!(kinetic > 0)) return false;
    out = {0.0, std::sqrt(2 * kinetic / ((m.m1 + m.m2) * m.l1 * m.l1)), gamma0, 0.0};
    return true;
}

std::vector<std::array<double, 2>> poincare_section(const model& m, const initial_state& s, double t_end, double tol) {
    validate(m, s);
    if (!m.is_double()) throw usage_error("Poincare sections are computed for the double pendulum");
    constexpr double pi = std::numbers::pi;
    // phi is compared modulo 2 pi: a crossing of any 2 k pi from below counts.
    auto wrapped = [&](double phi) { return phi - 2 * pi * std::nearbyint(phi / (2 * pi)); };
    chaotic_run_log log(search_method(m, tol), tol, 1);
    return with_free_steps<4>(search_method(m, tol), make_double_rhs(m), tol, integrate_options{}.max_steps, [&](auto& run) {
        run.start(state4{s.phi0, s.dphi0, s.gamma0, s.dgamma0}, 0.0);
        std::vector<std::array<double, 2>> out;
        double prev = wrapped(s.phi0);
        while (run.time() < t_end) {
            run.step();
            const state4& x = run.current();
            const double now = wrapped(x[0]);
            // A crossing of 0 from below within the step (not a jump across +-pi).
            if (prev < 0 && now >= 0 && x[1] > 0 && std::fabs(now - prev) < pi) {
                auto f = [&](double t) { return wrapped(run.at(t)[0]); };
                std::uintmax_t iters = 60;
                const auto r = boost::math::tools::toms748_solve(f, run.previous_time(), run.time(),
                                                                 boost::math::tools::eps_tolerance<double>(45), iters);
                const state4 probe = run.at(0.5 * (r.first + r.second));
                if (probe[1] > 0) out.push_back({wrapped(probe[2]), probe[3]});
            }
            prev = now;
        }
        return out;
    });
}

}  // namespace kyvadlo::sim
