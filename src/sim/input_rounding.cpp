#include "sim/input_rounding.hpp"

#include "sim/dual.hpp"
#include "sim/simulate.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

// GCC 12 reports odeint's stepper copies as "maybe uninitialized" (as in integrate.cpp).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

namespace kyvadlo::sim {

namespace {

struct problem {
    model m;
    initial_state s;
};

// The inputs of a problem, each a field that can be moved and its relative rounding: the
// start's, then the parameters. One pendulum's equations and closed forms take g and l only as
// w^2 = g/l, so g stands for that ratio, with the roundings of g, l and the division.
struct input {
    double* field;
    double rounding;
};
std::vector<input> inputs_of(problem& p) {
    std::vector<input> v{{&p.s.phi0, input_rounding}, {&p.s.dphi0, input_rounding}};
    if (p.m.is_double()) {
        for (double* f : {&p.s.gamma0, &p.s.dgamma0, &p.m.g, &p.m.l1, &p.m.l2, &p.m.m1, &p.m.m2})
            v.push_back({f, input_rounding});
    } else {
        v.push_back({&p.m.g, 1.5 * input_rounding});
        if (p.m.is_damped()) v.push_back({&p.m.c, input_rounding});
        if (p.m.is_driven())
            for (double* f : {&p.m.drive, &p.m.omega_drive}) v.push_back({f, input_rounding});
    }
    return v;
}

std::size_t start_inputs(const model& m) { return m.is_double() ? 4 : 2; }

void add(input_spread& total, const input_spread& one) {
    for (std::size_t k = 0; k < 4; ++k) total.component[k] += one.component[k];
    total.energy += one.energy;
}

// For each input, the problem's model with that input moved by a relative +eta and by -eta
// (inputs of the start leave the model as it is).
std::vector<std::pair<model, model>> models_moved(const problem& p, double eta) {
    problem q = p;
    const std::size_t n = inputs_of(q).size();
    std::vector<std::pair<model, model>> out;
    for (std::size_t i = 0; i < n; ++i) {
        problem hi = p, lo = p;
        if (i >= start_inputs(p.m)) {
            *inputs_of(hi)[i].field *= 1.0 + eta;
            *inputs_of(lo)[i].field *= 1.0 - eta;
        }
        out.emplace_back(hi.m, lo.m);
    }
    return out;
}

namespace odeint = boost::numeric::odeint;
using big_state = std::vector<double>;

// The state and, after it, its derivative by the logarithm of each input (d x / d ln p: the
// change per relative change, so that every block is of the state's own size and a relative
// tolerance suits them all).
template <std::size_t N, class Sys, class Make>
struct variational_rhs {
    problem base;
    Make make;
    Sys sys;
    std::vector<Sys> up, down;  // the equations with parameter i (after the start's) moved by +-eta
    static constexpr double eta = 1e-6;

    variational_rhs(const problem& p, Make mk) : base(p), make(mk), sys(mk(p.m)) {
        const auto moved = models_moved(p, eta);
        for (std::size_t i = start_inputs(p.m); i < moved.size(); ++i) {
            up.push_back(make(moved[i].first));
            down.push_back(make(moved[i].second));
        }
    }

    void operator()(const big_state& x, big_state& dx, double t) const {
        std::array<double, N> s, f;
        for (std::size_t k = 0; k < N; ++k) s[k] = x[k];
        sys(s, f, t);
        for (std::size_t k = 0; k < N; ++k) dx[k] = f[k];
        const std::size_t blocks = x.size() / N - 1, first_parameter = start_inputs(base.m);
        for (std::size_t i = 0; i < blocks; ++i) {
            std::array<dual, N> xd, fd;
            for (std::size_t k = 0; k < N; ++k) xd[k] = dual(s[k], x[N * (i + 1) + k]);
            sys(xd, fd, dual(t));
            for (std::size_t k = 0; k < N; ++k) dx[N * (i + 1) + k] = fd[k].d;
            if (i < first_parameter) continue;
            std::array<double, N> fu, fl;
            up[i - first_parameter](s, fu, t);
            down[i - first_parameter](s, fl, t);
            for (std::size_t k = 0; k < N; ++k) dx[N * (i + 1) + k] += (fu[k] - fl[k]) / (2.0 * eta);
        }
    }
};

template <std::size_t N, class Make>
input_spread variational_spread(const problem& p, std::span<const double> times, Make make) {
    using Sys = decltype(make(p.m));
    variational_rhs<N, Sys, Make> rhs(p, make);
    problem q = p;
    const auto in = inputs_of(q);
    const state4 x0{p.s.phi0, p.s.dphi0, p.s.gamma0, p.s.dgamma0};
    big_state x(x0.begin(), x0.begin() + N);
    x.resize(N * (in.size() + 1), 0.0);
    for (std::size_t i = 0; i < start_inputs(p.m); ++i) x[N * (i + 1) + i] = std::fabs(*in[i].field);

    constexpr double eta = variational_rhs<N, Sys, Make>::eta;
    const auto moved = models_moved(p, eta);  // made once: the observer runs at every step
    input_spread out;
    auto observe = [&](const big_state& y, double) {
        state4 xs{};
        for (std::size_t k = 0; k < N; ++k) xs[k] = y[k];
        input_spread here;  // the inputs' effects summed at this sample
        for (std::size_t i = 0; i < in.size(); ++i) {
            // The energy's change along the input's direction, by a central difference.
            state4 xh = xs, xl = xs;
            for (std::size_t k = 0; k < N; ++k) {
                const double d = y[N * (i + 1) + k];
                here.component[k] += in[i].rounding * std::fabs(d);
                xh[k] += eta * d;
                xl[k] -= eta * d;
            }
            here.energy += in[i].rounding * std::fabs((energy(moved[i].first, xh) - energy(moved[i].second, xl)) / (2.0 * eta));
        }
        for (std::size_t k = 0; k < 4; ++k) out.component[k] = std::fmax(out.component[k], here.component[k]);
        out.energy = std::fmax(out.energy, here.energy);
    };
    auto stepper = odeint::make_dense_output(1e-9, 1e-6, odeint::runge_kutta_dopri5<big_state>());
    // Observed at every step, not only at the samples: at 1e-6 the run's phase drifts from the
    // true motion's within a thousand periods, so the derivatives' values at a sample's time
    // would be those of another phase, but their envelope, the largest over the run, is right.
    if (!times.empty() && times.back() > 0.0)
        odeint::integrate_adaptive(stepper, rhs, x, 0.0, times.back(), 1e-3 * p.m.time_scale(), observe);
    return out;
}

}  // namespace

input_spread integrated_spread(const model& m, const initial_state& s, std::span<const double> times) {
    const problem p{m, s};
    switch (m.kind) {
    case model_kind::linear:
    case model_kind::linear_damped: return variational_spread<2>(p, times, make_linear_rhs);
    case model_kind::simple:
    case model_kind::damped: return variational_spread<2>(p, times, make_pendulum_rhs);
    case model_kind::double_pendulum: return variational_spread<4>(p, times, make_double_rhs);
    // phi and dphi's spread (the two-component equations); the work's and loss's are not propagated.
    case model_kind::driven:
    case model_kind::linear_driven: return variational_spread<2>(p, times, make_driven_rhs);
    }
    return {};
}

input_spread closed_form_spread(const model& m, const initial_state& s, std::span<const double> times,
                                const std::vector<state4>& x) {
    input_spread total;
    const problem base{m, s};
    std::vector<state4> y(times.size());
    std::vector<double> energy_x(times.size());  // the same for every input: computed once
    for (std::size_t j = 0; j < x.size(); ++j) energy_x[j] = energy(m, x[j]);
    problem probe = base;
    const std::size_t n = inputs_of(probe).size();
    for (std::size_t i = 0; i < n; ++i) {
        input_spread worst;
        for (const double sign : {-1.0, 1.0}) {
            problem p = base;
            const input in = inputs_of(p)[i];
            if (*in.field == 0.0) break;
            *in.field += sign * in.rounding * std::fabs(*in.field);
            closed_form_fill(p.m, p.s, times, y);
            for (std::size_t j = 0; j < y.size(); ++j) {
                for (std::size_t k = 0; k < 4; ++k)
                    worst.component[k] = std::fmax(worst.component[k], std::fabs(y[j][k] - x[j][k]));
                worst.energy = std::fmax(worst.energy, std::fabs(energy(p.m, y[j]) - energy_x[j]));
            }
        }
        add(total, worst);
    }
    return total;
}

input_spread closed_form_spread(const model& m, const initial_state& s, std::span<const double> times) {
    std::vector<state4> x(times.size());
    closed_form_fill(m, s, times, x);
    return closed_form_spread(m, s, times, x);
}

}  // namespace kyvadlo::sim
