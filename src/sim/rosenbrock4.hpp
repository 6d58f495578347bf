// A linearly implicit (Rosenbrock) method of order 4 with an embedded error estimate of order 3
// and a dense output of order 3, for the stiffly damped single pendulum: where c >> w the
// damping's fast decay bounds an explicit method's step by stability, not accuracy (dopri5
// needs ~2800 evaluations at c = 20 w whatever the tolerance), while this method's steps follow
// the slow motion. Written for two-component states with the system's exact Jacobian
// (Sys::jacobian), so each stage solves a 2 x 2 system directly.
//
// The method and its coefficients are those of Boost.Odeint's rosenbrock4 (Hairer & Wanner,
// Solving Ordinary Differential Equations II, section IV.7: six stages, stiffly accurate, the
// sixth giving the error estimate; gamma = 1/4), for autonomous systems (the models do not depend
// on t). Per step: one Jacobian, six right-hand sides. The step-size control: the error's max
// norm over the absolute tolerance, h_new = h clamp(0.9 err^(-1/4), 0.2, 6), no growth right
// after a rejected try.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

namespace kyvadlo::sim {

// Sys: operator()(const std::array<double, 2>& x, std::array<double, 2>& dxdt, double t) and
// std::array<double, 4> jacobian(const std::array<double, 2>& x), row-major.
template <std::size_t N, class Sys>
class rosenbrock4_dense {
    static_assert(N == 2, "rosenbrock4_dense: written for the single pendulum's two components");

public:
    using state = std::array<double, 2>;

    rosenbrock4_dense(Sys sys, double tol) : sys_(std::move(sys)), tol_(tol) {}

    void initialize(const state& x0, double t0, double dt0) {
        x_ = x0;
        t_ = t0;
        dt_ = dt0;
    }

    // One accepted step; false where 500 tries in a row were rejected.
    bool do_step() {
        constexpr double gamma = 0.25;
        constexpr double c21 = -0.5668800000000000e+01, a21 = 0.1544000000000000e+01;
        constexpr double c31 = -0.2430093356833875e+01, c32 = -0.2063599157091915e+00;
        constexpr double a31 = 0.9466785280815826e+00, a32 = 0.2557011698983284e+00;
        constexpr double c41 = -0.1073529058151375e+00, c42 = -0.9594562251023355e+01, c43 = -0.2047028614809616e+02;
        constexpr double a41 = 0.3314825187068521e+01, a42 = 0.2896124015972201e+01, a43 = 0.9986419139977817e+00;
        constexpr double c51 = 0.7496443313967647e+01, c52 = -0.1024680431464352e+02, c53 = -0.3399990352819905e+02,
                         c54 = 0.1170890893206160e+02;
        constexpr double a51 = 0.1221224509226641e+01, a52 = 0.6019134481288629e+01, a53 = 0.1253708332932087e+02,
                         a54 = -0.6878860361058950e+00;
        constexpr double c61 = 0.8083246795921522e+01, c62 = -0.7981132988064893e+01, c63 = -0.3152159432874371e+02,
                         c64 = 0.1631930543123136e+02, c65 = -0.6058818238834054e+01;
        const state& x = x_;
        state f0;
        sys_(x, f0, t_);
        const std::array<double, 4> jac = sys_.jacobian(x);
        bool rejected = false;
        for (int tries = 0; tries < 500; ++tries) {
            const double h = dt_, t = t_;
            // M = I / (gamma h) - J, solved by Cramer's rule.
            const double m00 = 1.0 / (gamma * h) - jac[0], m01 = -jac[1], m10 = -jac[2], m11 = 1.0 / (gamma * h) - jac[3];
            const double inv_det = 1.0 / (m00 * m11 - m01 * m10);
            auto solve = [&](const state& r) {
                return state{(m11 * r[0] - m01 * r[1]) * inv_det, (m00 * r[1] - m10 * r[0]) * inv_det};
            };
            const double ih = 1.0 / h;
            state tmp, f;
            const state g1 = solve(f0);
            for (std::size_t i = 0; i < 2; ++i) tmp[i] = x[i] + a21 * g1[i];
            sys_(tmp, f, t);
            for (std::size_t i = 0; i < 2; ++i) f[i] += c21 * g1[i] * ih;
            const state g2 = solve(f);
            for (std::size_t i = 0; i < 2; ++i) tmp[i] = x[i] + a31 * g1[i] + a32 * g2[i];
            sys_(tmp, f, t);
            for (std::size_t i = 0; i < 2; ++i) f[i] += (c31 * g1[i] + c32 * g2[i]) * ih;
            const state g3 = solve(f);
            for (std::size_t i = 0; i < 2; ++i) tmp[i] = x[i] + a41 * g1[i] + a42 * g2[i] + a43 * g3[i];
            sys_(tmp, f, t);
            for (std::size_t i = 0; i < 2; ++i) f[i] += (c41 * g1[i] + c42 * g2[i] + c43 * g3[i]) * ih;
            const state g4 = solve(f);
            for (std::size_t i = 0; i < 2; ++i) tmp[i] = x[i] + a51 * g1[i] + a52 * g2[i] + a53 * g3[i] + a54 * g4[i];
            sys_(tmp, f, t);
            for (std::size_t i = 0; i < 2; ++i) f[i] += (c51 * g1[i] + c52 * g2[i] + c53 * g3[i] + c54 * g4[i]) * ih;
            const state g5 = solve(f);
            for (std::size_t i = 0; i < 2; ++i) tmp[i] += g5[i];
            sys_(tmp, f, t);
            for (std::size_t i = 0; i < 2; ++i)
                f[i] += (c61 * g1[i] + c62 * g2[i] + c63 * g3[i] + c64 * g4[i] + c65 * g5[i]) * ih;
            const state err = solve(f);
            const double e = std::fmax(std::fabs(err[0]), std::fabs(err[1])) / tol_;
            const double grow = e > 0.0 ? 0.9 * std::pow(e, -0.25) : 6.0;
            if (!(e <= 1.0)) {
                dt_ = h * std::fmax(0.2, std::fmin(grow, 1.0));
                rejected = true;
                continue;
            }
            x_old_ = x_;
            t_old_ = t;
            for (std::size_t i = 0; i < 2; ++i) {
                x_[i] = tmp[i] + err[i];
                cont3_[i] = d21 * g1[i] + d22 * g2[i] + d23 * g3[i] + d24 * g4[i] + d25 * g5[i];
                cont4_[i] = d31 * g1[i] + d32 * g2[i] + d33 * g3[i] + d34 * g4[i] + d35 * g5[i];
            }
            t_ = t + h;
            dt_ = h * std::fmin(rejected ? 1.0 : 6.0, std::fmax(0.2, grow));
            return true;
        }
        return false;
    }

    // The state at t in [previous_time(), current_time()] (order 3).
    void calc_state(double t, state& out) const {
        const double s = (t - t_old_) / (t_ - t_old_), s1 = 1.0 - s;
        for (std::size_t i = 0; i < 2; ++i)
            out[i] = x_old_[i] * s1 + s * (x_[i] + s1 * (cont3_[i] + s * cont4_[i]));
    }

    const state& current_state() const { return x_; }
    double current_time() const { return t_; }
    double previous_time() const { return t_old_; }
    double current_time_step() const { return dt_; }

private:
    static constexpr double d21 = 0.1012623508344586e+02, d22 = -0.7487995877610167e+01, d23 = -0.3480091861555747e+02,
                            d24 = -0.7992771707568823e+01, d25 = 0.1025137723295662e+01;
    static constexpr double d31 = -0.6762803392801253e+00, d32 = 0.6087714651680015e+01, d33 = 0.1643084320892478e+02,
                            d34 = 0.2476722511418386e+02, d35 = -0.6594389125716872e+01;
    Sys sys_;
    double tol_;
    state x_{}, x_old_{}, cont3_{}, cont4_{};
    double t_ = 0.0, t_old_ = 0.0, dt_ = 0.0;
};

}  // namespace kyvadlo::sim
