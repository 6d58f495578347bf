#include "sim/stability.hpp"

#include "sim/dual.hpp"
#include "sim/models.hpp"

#include <array>
#include <cmath>
#include <numbers>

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

// Eigenvalues of a real 2x2 matrix.
std::array<std::complex<double>, 2> eig2(double a, double b, double c, double d) {
    const double half_tr = 0.5 * (a + d);
    const double det = a * d - b * c;
    const std::complex<double> root = std::sqrt(std::complex<double>(half_tr * half_tr - det));
    return {half_tr + root, half_tr - root};
}

// Classification of a planar equilibrium from the trace and determinant of its Jacobian.
void classify2(equilibrium& e, bool conservative) {
    const auto& J = e.jacobian;
    const double tr = J[0][0] + J[1][1];
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    const double disc = tr * tr - 4.0 * det;
    const double scale = std::fmax(tr * tr, std::fabs(det));
    const double rel = 1e-12;
    const auto ev = eig2(J[0][0], J[0][1], J[1][0], J[1][1]);
    e.eigenvalues = {ev[0], ev[1]};
    if (det < -rel * scale) {
        e.type = "saddle";
        e.stable = false;
        e.note = "real eigenvalues of opposite sign";
    } else if (std::fabs(det) <= rel * scale) {
        e.type = "degenerate (zero eigenvalue)";
        e.stable = false;
        e.note = "linearisation does not decide";
    } else if (std::fabs(tr) <= rel * std::sqrt(std::fabs(det))) {
        e.type = "centre";
        e.stable = conservative;
        e.note = conservative
                     ? "purely imaginary eigenvalues; stable because the energy H is conserved "
                       "and has a strict minimum here (linearisation alone does not decide)"
                     : "purely imaginary eigenvalues";
    } else {
        const std::string dir = tr < 0.0 ? "stable" : "unstable";
        e.stable = tr < 0.0;
        if (std::fabs(disc) <= rel * scale) {
            e.type = dir + " degenerate node";
            e.note = "repeated real eigenvalue (critical damping)";
        } else if (disc < 0.0) {
            e.type = dir + " focus";
            e.note = "complex eigenvalues with real part " + std::string(tr < 0 ? "< 0" : "> 0");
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

// Double pendulum: the Jacobian at rest is [[0, I], [A, 0]] in (phi, gamma) blocks; its
// eigenvalues are +-sqrt(mu) for the eigenvalues mu of A.
equilibrium spatial(const double_rhs& sys, std::string name, double phi, double gam) {
    equilibrium e;
    e.name = std::move(name);
    e.state = {phi, 0.0, gam, 0.0};
    e.jacobian = jacobian_of<4>(sys, std::array<double, 4>{phi, 0.0, gam, 0.0});
    const auto& J = e.jacobian;
    // Accelerations depend on the velocities only quadratically, so these vanish at rest.
    const auto mu = eig2(J[1][0], J[1][2], J[3][0], J[3][2]);
    int unstable = 0;
    for (const auto& m : mu) {
        const std::complex<double> r = std::sqrt(m);
        e.eigenvalues.push_back(r);
        e.eigenvalues.push_back(-r);
        if (m.real() > 0.0) ++unstable;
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
        return {spatial(sys, "down-down (0, 0)", 0.0, 0.0), spatial(sys, "down-up (0, pi)", 0.0, pi),
                spatial(sys, "up-down (pi, 0)", pi, 0.0), spatial(sys, "up-up (pi, pi)", pi, pi)};
    }
    }
    return {};
}

}  // namespace kyvadlo::sim
