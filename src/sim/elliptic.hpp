// Complete and incomplete elliptic integrals of the first kind and the Jacobi elliptic
// functions, evaluated in long double from the complementary modulus k' so that they stay
// accurate as k -> 1 (the pendulum near its separatrix).
//
// Why not Boost.Math: ellint_1(k) takes k, and k = sin(phi0/2) rounds away the digits of
// k' = cos(phi0/2) that K depends on near the separatrix (9 digits lost at 179.99 deg);
// Boost 1.74's jacobi_elliptic returns dn 0.2-0.6 % off near u = K (mod 2K) (docs/numerics.md).
#pragma once

#include <vector>

namespace kyvadlo::sim {

// Arithmetic-geometric mean of a, b >= 0.
long double agm(long double a, long double b);

// K(k) = pi / (2 AGM(1, k')), from the complementary modulus k' in (0, 1].
long double ellint_k_from_kp(long double kp);

// The quarter periods K = K(k), K' = K(k') and the nome q = exp(-pi K'/K) of the modulus k,
// from k and k' = sqrt(1 - k^2) both given, each formed without cancellation by the caller: K
// depends on the digits of k' as k -> 1, K' on those of k as k -> 0. At k = 0, K' is infinite
// and q = 0.
struct quarter_periods {
    long double K, Kp, q;
};
quarter_periods quarter_periods_of(long double k, long double kp);

// F(a | k) for the amplitude a given by its sine and cosine (s, c; scaled to s^2 + c^2 = 1),
// a in (-pi, pi], from the complementary modulus k' in (0, 1], through Carlson's R_F.
// Taking sin and cos rather than a keeps F accurate near a = pi/2 where k' is tiny: there F
// depends on cos a to relative, not absolute, accuracy.
long double ellint_f(long double s, long double c, long double kp);

struct jacobi_values {
    long double am;  // amplitude am(u | k), continuous and unbounded in u
    long double sn, cn, dn;
};

// am, sn, cn, dn for the modulus k (0 <= k < 1) with k' = sqrt(1 - k^2) given, through the
// descending Landen (AGM) transformation (within 1e-9 of k = 1, the expansion about the
// separatrix instead); dn is formed as sqrt(k'^2 + k^2 cn^2), which keeps
// full relative accuracy near u = K. The Landen sequence is computed once per modulus.
class jacobi_elliptic {
public:
    jacobi_elliptic(long double k, long double kp);
    jacobi_values at(long double u) const;
    // The same, always descending in long double (for values that many others build on).
    jacobi_values at_precise(long double u) const;
    long double quarter_period() const { return quarter_; }  // K(k)

private:
    struct reduced {
        long double m, r, sign;  // u = r + 2K m, |r| <= K; sign = (-1)^m
    };
    reduced reduce(long double u) const;
    jacobi_values near_separatrix(long double m, long double r, long double sign) const;
    static constexpr int max_steps = 64;
    long double k_, kp_;
    // c_n / a_n, n = 0 .. n_: as long as the descent (a handful of steps away from the
    // separatrix), not max_steps + 1 of them: an animation may hold 10 000 of these.
    std::vector<long double> ratio_;
    long double scale_ = 1.0L;          // 2^N a_N
    long double quarter_ = 0.0L;        // K = pi / (2 a_N)
    int n_ = 0;
    bool fast_ = false;                 // descend in double (k' >= 1e-2)
    bool separatrix_ = false;           // expand about k = 1 instead (k' <= 1e-9)
};

}  // namespace kyvadlo::sim
