#include "sim/stability.hpp"

#include "core/error.hpp"

#include "sim/dual.hpp"
#include "sim/eigen2.hpp"
#include "sim/models.hpp"
#include "sim/normal_modes.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace {

template <std::size_t N, class Sys>
std::vector<std::vector<double>> jacobian_of(const Sys& sys, const std::array<double, N>& x) {
    std::vector<std::vector<double>> J(N, std::vector<double>(N));
    for (std::size_t j = 0; j < N; ++j) {
        std::array<dual, N> xd, dx;
        for (std::size_t i = 0; i < N; ++i) xd[i] = dual(x[i], i == j ? 1.0 : 0.0);
        sys(xd, dx, 0.0);
        for (std::size_t i = 0; i < N; ++i) J[i][j] = dx[i].d;
    }
    return J;
}

// Classification of a planar equilibrium from the signs of the determinant, the trace and the
// discriminant of its Jacobian, each taken as zero only within the rounding of the entries it is
// made of: a damping many orders above or below w still has a non-zero trace and determinant.
// Where one is zero within rounding, the eigenvalues printed are those of the class named (a
// zero root, a purely imaginary pair, a repeated real root), and the note says it was so decided.
void classify2(equilibrium& e, bool conservative) {
    const auto& J = e.jacobian;
    const eigen2 ev = eigenvalues2(J[0][0], J[0][1], J[1][0], J[1][1]);
    // The larger first, as tr/2 + root, tr/2 - root (a complex pair: +i first).
    if (ev.large.imag() == 0.0 && ev.small.real() > ev.large.real())
        e.eigenvalues = {ev.small, ev.large};
    else
        e.eigenvalues = {ev.large, ev.small};
    const double tr = 2.0 * ev.half_trace;
    if (ev.det_zero()) {
        e.type = "degenerate (zero eigenvalue)";
        e.stable = false;
        e.eigenvalues = {std::max(tr, 0.0), std::min(tr, 0.0)};  // det = 0: the roots 0 and tr
        e.note = ev.det == 0.0 ? "linearisation does not decide"
                               : fmt::format("det zero within rounding (|det| = {:.3g} <= {:.3g}): a zero "
                                             "eigenvalue; linearisation does not decide",
                                             std::fabs(ev.det), ev.det_bound);
    } else if (ev.det < 0.0) {
        e.type = "saddle";
        e.stable = false;
        e.note = "real eigenvalues of opposite sign";
    } else if (ev.trace_zero()) {
        e.type = "centre";
        e.stable = conservative;
        const double im = std::sqrt(ev.det);  // tr = 0: the roots +-i sqrt(det)
        e.eigenvalues = {{0.0, im}, {0.0, -im}};
        e.note = conservative
                     ? "purely imaginary eigenvalues; stable because the energy H is conserved "
                       "and has a strict minimum here (linearisation alone does not decide)"
                     : "purely imaginary eigenvalues";
        if (tr != 0.0)
            e.note += fmt::format(" (trace zero within rounding: |tr| = {:.3g} <= {:.3g})", std::fabs(tr),
                                  ev.trace_bound);
    } else {
        const bool decays = ev.half_trace < 0.0;
        const std::string dir = decays ? "stable" : "unstable";
        e.stable = decays;
        if (ev.disc_zero()) {
            e.type = dir + " degenerate node";
            e.eigenvalues = {ev.half_trace, ev.half_trace};  // disc = 0: the double root tr/2
            e.note = ev.disc == 0.0
                         ? "repeated real eigenvalue (critical damping)"
                         : fmt::format("critically damped within rounding: the discriminant tr^2/4 - det is "
                                       "{:.3g} of its terms' size, within their rounding ({:.3g}); the "
                                       "repeated real eigenvalue tr/2",
                                       ev.disc / ev.disc_size, ev.disc_bound / ev.disc_size);
        } else if (ev.disc < 0.0) {
            e.type = dir + " focus";
            e.note = "complex eigenvalues with real part " + std::string(decays ? "< 0" : "> 0");
        } else {
            e.type = dir + " node";
            e.note = "distinct real eigenvalues of one sign";
        }
    }
}

template <class Sys>
equilibrium planar(const Sys& sys, std::string name, double phi, bool conservative) {
    equilibrium e;
    e.name = std::move(name);
    e.state = {phi, 0.0};
    e.jacobian = jacobian_of<2>(sys, std::array<double, 2>{phi, 0.0});
    classify2(e, conservative);
    return e;
}

// Double pendulum at rest: the Jacobian is [[0, I], [A, 0]] in (phi, gamma) blocks, A = -M^-1 K,
// and its eigenvalues are +-sqrt(-W^2) for the roots W^2 of det(K - W^2 M) = 0. Those come from
// the parameters (rest_mode_roots), not from A: A's determinant cancels by the mass ratio.
equilibrium spatial(const model& m, const double_rhs& sys, std::string name, double phi, double gam) {
    equilibrium e;
    e.name = std::move(name);
    e.state = {phi, 0.0, gam, 0.0};
    e.jacobian = jacobian_of<4>(sys, std::array<double, 4>{phi, 0.0, gam, 0.0});
    const auto roots = rest_mode_roots(m, std::cos(phi), std::cos(gam));
    int unstable = 0;
    for (const double w2 : roots) {
        const std::complex<double> r = w2 > 0.0 ? std::complex<double>(0.0, std::sqrt(w2))
                                                : std::complex<double>(std::sqrt(-w2), 0.0);
        e.eigenvalues.push_back(r);
        e.eigenvalues.push_back(-r);
        if (w2 < 0.0) ++unstable;
    }
    if (unstable == 0) {
        e.type = "centre";
        e.stable = true;
        e.note = "two imaginary pairs (two normal modes); stable because E is conserved and has "
                 "a strict minimum here";
    } else if (unstable == 1) {
        e.type = "saddle-centre";
        e.note = "one real pair (unstable) and one imaginary pair";
    } else {
        e.type = "saddle-saddle";
        e.note = "two real pairs: unstable in both modes";
    }
    return e;
}

}  // namespace

std::vector<equilibrium> equilibria(const model& m) {
    validate(m);
    constexpr double pi = std::numbers::pi;
    switch (m.kind) {
    case model_kind::linear:
    case model_kind::linear_damped:
        return {planar(make_linear_rhs(m), "origin", 0.0, m.c == 0.0)};
    case model_kind::simple:
    case model_kind::damped: {
        const auto sys = make_pendulum_rhs(m);
        return {planar(sys, "bottom (2k pi, 0)", 0.0, m.c == 0.0),
                planar(sys, "top ((2k+1) pi, 0)", pi, m.c == 0.0)};
    }
    case model_kind::double_pendulum: {
        const auto sys = make_double_rhs(m);
        return {spatial(m, sys, "down-down (0, 0)", 0.0, 0.0), spatial(m, sys, "down-up (0, pi)", 0.0, pi),
                spatial(m, sys, "up-down (pi, 0)", pi, 0.0), spatial(m, sys, "up-up (pi, pi)", pi, pi)};
    }
    case model_kind::driven:
    case model_kind::linear_driven:
        throw value_error("model", std::string(to_string(m.kind)), "a model without a drive: the driven pendulum's equation depends on t, so it has no fixed points");
    }
    return {};
}

}  // namespace kyvadlo::sim
