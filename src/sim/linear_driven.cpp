#include "sim/linear_driven.hpp"

#include "sim/exact_linear.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

namespace kyvadlo::sim {

namespace {

using L = long double;
using C = std::complex<L>;

// An upper triangular 3x3 matrix: its diagonal and its three entries above it.
struct tri {
    C d0, d1, d2, u01, u12, u02;
};

tri mul(const tri& x, const tri& y) {
    return {x.d0 * y.d0, x.d1 * y.d1, x.d2 * y.d2, x.d0 * y.u01 + x.u01 * y.d1, x.d1 * y.u12 + x.u12 * y.d2,
            x.d0 * y.u02 + x.u01 * y.u12 + x.u02 * y.d2};
}

L size(const tri& x) {
    return std::max({std::abs(x.d0), std::abs(x.d1), std::abs(x.d2), std::abs(x.u01), std::abs(x.u12), std::abs(x.u02)});
}

// exp(t B), B = [[l1, 1, 0], [0, l2, 1], [0, 0, mu]]: Taylor's series of t B / 2^s, whose entries
// are at most 1/2, then s squarings (Higham, Functions of Matrices, 2008, ch. 10). The entries
// above the diagonal are the divided differences of s -> e^{st} at the nodes (Opitz 1964).
tri exp_bidiagonal(C l1, C l2, C mu, L t) {
    const L norm = t * (std::max({std::abs(l1), std::abs(l2), std::abs(mu)}) + 1.0L);
    const int s = norm > 0.5L ? int(std::ceil(std::log2(norm / 0.5L))) : 0;
    const L h = std::ldexp(t, -s);
    const tri x{h * l1, h * l2, h * mu, C(h), C(h), C(0)};
    tri e{C(1), C(1), C(1), C(0), C(0), C(0)};
    tri term = e;
    for (int k = 1; k < 40; ++k) {
        term = mul(term, x);
        const L inv = 1.0L / L(k);
        for (C* f : {&term.d0, &term.d1, &term.d2, &term.u01, &term.u12, &term.u02}) *f *= inv;
        e = {e.d0 + term.d0, e.d1 + term.d1, e.d2 + term.d2, e.u01 + term.u01, e.u12 + term.u12, e.u02 + term.u02};
        if (size(term) < std::numeric_limits<L>::epsilon() * 1e-3L) break;
    }
    for (int k = 0; k < s; ++k) e = mul(e, e);
    return e;
}

// The characteristic roots of s^2 + c s + w^2, l1 the slower: -a +- i sqrt(w^2 - a^2) under
// critical damping (the square root of (w - a)(w + a), exact as the roots meet), else
// l2 = -(a + b), l1 = -w^2 / (a + b) with b = sqrt((a - w)(a + w)), without cancellation.
std::array<C, 2> roots(L w2, L c) {
    const L w = std::sqrt(w2), a = 0.5L * c, d = (a - w) * (a + w);
    if (d < 0.0L) {
        const L b = std::sqrt(-d);
        return {C(-a, b), C(-a, -b)};
    }
    const L b = std::sqrt(d);
    return {C(-w2 / (a + b)), C(-(a + b))};
}

}  // namespace

linear_drive make_linear_drive(const model& m) {
    return {m.g / m.l, m.c, m.drive, m.omega_drive, m.drive_phase};
}

state2 linear_driven_exact(const linear_drive& p, double phi0, double v0, double t) {
    const state2 free = linear_exact(p.w2, p.c, phi0, v0, t);
    if (p.a == 0.0) return free;
    const auto l = roots(p.w2, p.c);
    const tri e = exp_bidiagonal(l[0], l[1], C(0.0L, p.wd), t);
    // y = e^{st}[l1, l2, iW] and y' = l1 y + e^{st}[l2, iW] (the first row of B exp(tB)).
    const C y = e.u02, dy = l[0] * e.u02 + e.u12;
    const C force = std::polar(L(p.a), L(p.psi));
    return {double(L(free[0]) + std::real(force * y)), double(L(free[1]) + std::real(force * dy))};
}

void linear_driven_fill(const linear_drive& p, double phi0, double v0, std::span<const double> times,
                        std::span<state4> out) {
    if (out.size() != times.size()) throw std::logic_error("linear_driven_fill: as many states as times");
    // Gauss-Legendre's 8 nodes on [-1, 1] (Abramowitz & Stegun 25.4.30), symmetric pairs.
    static constexpr std::array<L, 4> node{0.183434642495649804939476142360184L, 0.525532409916328985817739049189181L,
                                           0.796666477413626739591553936475830L, 0.960289856497536231683560868569473L};
    static constexpr std::array<L, 4> weight{0.362683783378361982965150449277196L, 0.313706645877887287337962201986601L,
                                             0.222381034453374470544355994426241L, 0.101228536290376259152531354309861L};
    const auto l = roots(p.w2, p.c);
    const L slow = std::max({L(p.wd), std::abs(l[0]), L(std::sqrt(p.w2))}), fast = std::abs(l[1]);
    auto integrands = [&](L s) {
        const state2 x = linear_driven_exact(p, phi0, v0, double(s));
        const L v = x[1];
        return std::array<L, 2>{L(p.a) * std::cos(L(p.wd) * s + L(p.psi)) * v, L(p.c) * v * v};
    };
    L t = 0.0L, work = 0.0L, loss = 0.0L;
    for (std::size_t i = 0; i < times.size(); ++i) {
        const L end = times[i];
        while (t < end) {
            // A quarter radian of the fastest motion still present a piece: the fast root's
            // transient only while it has not decayed below rounding (e^-50).
            const L rate = std::fabs(l[1].real()) * t < 50.0L ? std::max(slow, fast) : slow;
            const L piece = std::min(end - t, 0.25L / rate);
            const L mid = t + 0.5L * piece, half = 0.5L * piece;
            for (std::size_t k = 0; k < node.size(); ++k)
                for (const L sign : {-1.0L, 1.0L}) {
                    const auto f = integrands(mid + sign * half * node[k]);
                    work += half * weight[k] * f[0];
                    loss += half * weight[k] * f[1];
                }
            t = piece == end - t ? end : t + piece;
        }
        const state2 x = linear_driven_exact(p, phi0, v0, times[i]);
        out[i] = {x[0], x[1], double(work), double(loss)};
    }
}

}  // namespace kyvadlo::sim
