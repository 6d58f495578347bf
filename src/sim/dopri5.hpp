// The Dormand-Prince 5(4) method with its dense output, written for fixed-size states.
//
// The steps are Boost.Odeint's make_dense_output(tol, 0, runge_kutta_dopri5) to the bit: the
// same stages in the same order of operations, the same error norm (max |err_i| / tol) and the
// same step-size control (0.9 err^(-1/3), at least a fifth, on a rejected step; 0.9 err^(-1/5),
// at most 5x, after an accepted one with err < 1/2), so both take the same steps and count the
// same right-hand-side evaluations (tested). What differs is the sampling: odeint evaluates the
// continuous extension (of order 4) from its seven stages at every sample, with seven
// divisions; here each accepted step sums the stages once into five numbers a component, and a
// sample costs a few multiply-adds a component. The samples
// agree with odeint's to rounding (tested).
#pragma once

#include "sim/error_norm.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

namespace kyvadlo::sim {


// Sys: void operator()(const std::array<double, N>& x, std::array<double, N>& dxdt, double t).
template <std::size_t N, class Sys>
class dopri5_dense {
public:
    using state = std::array<double, N>;

    dopri5_dense(Sys sys, double tol) : sys_(std::move(sys)), tol_(tol) {}

    void initialize(const state& x0, double t0, double dt0) {
        x_ = x0;
        t_ = t0;
        dt_ = dt0;
        sys_(x_, dxdt_, t_);
    }

    // One accepted step (rejected tries are retried with a smaller dt, as odeint does); returns
    // false where 500 tries in a row were rejected.
    // flatten: the six right-hand sides inlined (GCC declines the double pendulum's by size, and
    // its integrations are markedly faster inlined).
    [[gnu::flatten]] bool do_step() {
        constexpr double b21 = 1.0 / 5, a2 = 1.0 / 5, a3 = 3.0 / 10, a4 = 4.0 / 5, a5 = 8.0 / 9;
        constexpr double b31 = 3.0 / 40, b32 = 9.0 / 40;
        constexpr double b41 = 44.0 / 45, b42 = -56.0 / 15, b43 = 32.0 / 9;
        constexpr double b51 = 19372.0 / 6561, b52 = -25360.0 / 2187, b53 = 64448.0 / 6561, b54 = -212.0 / 729;
        constexpr double b61 = 9017.0 / 3168, b62 = -355.0 / 33, b63 = 46732.0 / 5247, b64 = 49.0 / 176,
                         b65 = -5103.0 / 18656;
        constexpr double c1 = 35.0 / 384, c3 = 500.0 / 1113, c4 = 125.0 / 192, c5 = -2187.0 / 6784, c6 = 11.0 / 84;
        constexpr double dc1 = c1 - 5179.0 / 57600, dc3 = c3 - 7571.0 / 16695, dc4 = c4 - 393.0 / 640,
                         dc5 = c5 - -92097.0 / 339200, dc6 = c6 - 187.0 / 2100, dc7 = -1.0 / 40;
        const state& x = x_;
        const state& k1 = dxdt_;
        for (int tries = 0; tries < 500; ++tries) {
            const double dt = dt_, t = t_;
            state tmp, xn, k2, k3, k4, k5, k6, k7, err;
            for (std::size_t i = 0; i < N; ++i) tmp[i] = 1.0 * x[i] + dt * b21 * k1[i];
            sys_(tmp, k2, t + dt * a2);
            for (std::size_t i = 0; i < N; ++i) tmp[i] = 1.0 * x[i] + dt * b31 * k1[i] + dt * b32 * k2[i];
            sys_(tmp, k3, t + dt * a3);
            for (std::size_t i = 0; i < N; ++i)
                tmp[i] = 1.0 * x[i] + dt * b41 * k1[i] + dt * b42 * k2[i] + dt * b43 * k3[i];
            sys_(tmp, k4, t + dt * a4);
            for (std::size_t i = 0; i < N; ++i)
                tmp[i] = 1.0 * x[i] + dt * b51 * k1[i] + dt * b52 * k2[i] + dt * b53 * k3[i] + dt * b54 * k4[i];
            sys_(tmp, k5, t + dt * a5);
            for (std::size_t i = 0; i < N; ++i)
                tmp[i] = 1.0 * x[i] + dt * b61 * k1[i] + dt * b62 * k2[i] + dt * b63 * k3[i] + dt * b64 * k4[i] +
                         dt * b65 * k5[i];
            sys_(tmp, k6, t + dt);
            for (std::size_t i = 0; i < N; ++i)
                xn[i] = 1.0 * x[i] + dt * c1 * k1[i] + dt * c3 * k3[i] + dt * c4 * k4[i] + dt * c5 * k5[i] +
                        dt * c6 * k6[i];
            sys_(xn, k7, t + dt);
            double max_err = 0.0;
            for (std::size_t i = 0; i < N; ++i) {
                err[i] = dt * dc1 * k1[i] + dt * dc3 * k3[i] + dt * dc4 * k4[i] + dt * dc5 * k5[i] +
                         dt * dc6 * k6[i] + dt * dc7 * k7[i];
                // odeint's rel_error with eps_rel = 0, then its infinity norm.
                max_err = worse(max_err, std::fabs(std::fabs(err[i]) / (tol_ + 0.0 * (std::fabs(x[i]) + std::fabs(dt) * std::fabs(k1[i])))));
            }
            // NaN (stages that overflowed) rejects the try too, and shrinks it fivefold.
            if (!(max_err <= 1.0)) {
                dt_ = dt * std::fmax(9.0 / 10 * std::pow(max_err, -1.0 / 3), 1.0 / 5);
                continue;
            }
            // The interpolant of this step, odeint's polynomial regrouped: with
            // A = th^2 (3 - 2 th), B = th^2 (th - 1), C = th^2 (th - 1)^2, D = th (th - 1)^2 and
            // X_i = (p_i - q_i th) / r_i, x(th) = x + dt sum_i b_i(th) k_i is
            // x + A P + C (Q - th R) + D dt k1 + B dt k7, with the sums P, Q, R formed once here.
            constexpr double p1 = 5.0 * 2558722523LL / 11282082432LL, q1 = 5.0 * 31403016 / 11282082432LL;
            constexpr double p3 = 100.0 * 882725551 / 32700410799LL, q3 = 100.0 * 15701508 / 32700410799LL;
            constexpr double p4 = 25.0 * 443332067 / 1880347072LL, q4 = 25.0 * 31403016 / 1880347072LL;
            constexpr double p5 = 32805.0 * 23143187 / 199316789632LL, q5 = 32805.0 * 3489224 / 199316789632LL;
            constexpr double p6 = 55.0 * 29972135 / 822651844, q6 = 55.0 * 7076736 / 822651844;
            constexpr double p7 = 10.0 * 7414447 / 29380423, q7 = 10.0 * 829305 / 29380423;
            for (std::size_t i = 0; i < N; ++i) {
                auto& r = poly_[i];
                r[0] = dt * (c1 * k1[i] + c3 * k3[i] + c4 * k4[i] + c5 * k5[i] + c6 * k6[i]);
                r[1] = dt * (-p1 * k1[i] + p3 * k3[i] - p4 * k4[i] + p5 * k5[i] - p6 * k6[i] + p7 * k7[i]);
                r[2] = dt * (-q1 * k1[i] + q3 * k3[i] - q4 * k4[i] + q5 * k5[i] - q6 * k6[i] + q7 * k7[i]);
                r[3] = dt * k1[i];
                r[4] = dt * k7[i];
            }
            x_old_ = x_;
            t_old_ = t;
            x_ = xn;
            dxdt_ = k7;
            t_ = t + dt;
            inv_dt_ = 1.0 / (t_ - t_old_);
            double e = max_err;
            if (e < 0.5) {
                e = std::fmax(std::pow(5.0, -5.0), e);
                dt_ = dt * (9.0 / 10 * std::pow(e, -1.0 / 5));
            }
            return true;
        }
        return false;
    }

    // The state at t in [previous_time(), current_time()].
    void calc_state(double t, state& out) const {
        const double th = (t - t_old_) * inv_dt_;
        const double m = th - 1.0, th2 = th * th;
        const double a = th2 * (3.0 - 2.0 * th), b = th2 * m, c = th2 * m * m, d = th * m * m;
        for (std::size_t i = 0; i < N; ++i) {
            const auto& r = poly_[i];
            out[i] = x_old_[i] + a * r[0] + c * (r[1] - th * r[2]) + d * r[3] + b * r[4];
        }
    }

    const state& current_state() const { return x_; }
    double current_time() const { return t_; }
    double previous_time() const { return t_old_; }
    double current_time_step() const { return dt_; }

private:
    Sys sys_;
    double tol_;
    state x_{}, dxdt_{}, x_old_{};
    std::array<std::array<double, 5>, N> poly_{};
    double t_ = 0.0, t_old_ = 0.0, dt_ = 0.0, inv_dt_ = 0.0;
};

}  // namespace kyvadlo::sim
