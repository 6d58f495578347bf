// The exact solution of the simple (nonlinear, undamped) pendulum phi'' + w^2 sin phi = 0
// for any initial state, through Jacobi elliptic functions evaluated from k' (elliptic.hpp).
//
// With H = v^2/2 - w^2 cos phi and k^2 = (H + w^2) / (2 w^2) = sin^2(phi0/2) + (v0/2w)^2:
// - libration (k < 1):  sin(phi/2) = k sn(w t + u0 | k),  v = 2 k w cn(w t + u0 | k);
//                       phi is formed as 2 atan2(k sn, dn), dn = sqrt(k'^2 + k^2 cn^2).
// - rotation (k > 1):   phi/2 = am(k w t + u0 | 1/k),  v = 2 k w dn(k w t + u0 | 1/k), signed
//                       by the direction of motion; phi is continuous (not wrapped).
// - separatrix (k = 1): phi = 4 atan(tanh((w t + u0)/2)),  v = 2 w / cosh(w t + u0).
// k'^2 = cos^2(phi0/2) - (v0/2w)^2 is formed directly, never as 1 - k^2.
#pragma once

#include "sim/elliptic.hpp"
#include "sim/exact_series.hpp"
#include "sim/models.hpp"

#include <optional>
#include <span>
#include <variant>
#include <vector>

namespace kyvadlo::sim {

enum class motion_regime { libration, separatrix, rotation };

class simple_exact {
public:
    // w2 = g/l, the same double that the equations of motion use, so that the closed form and
    // an integration solve exactly the same problem (near the separatrix a 1-ulp difference in
    // w^2 is visible).
    simple_exact(double w2, double phi0, double v0);

    state2 at(double t) const;
    // The states at many times. For equally spaced times the samples step from one to the next
    // (simple_exact_samples): the same values to rounding, at a fraction of the cost.
    std::vector<state2> at(std::span<const double> times) const;
    // The same into the first two elements of each of `out` (state2 or state4; the rest kept).
    template <class State>
    void fill(std::span<const double> times, std::span<State> out) const;
    motion_regime regime() const { return regime_; }
    // The start it was made from, as given.
    initial_state start() const { return start_; }
    // Libration: the full period 4K/w. Rotation: the time of one turn 2K(1/k)/(k w).
    // Separatrix: infinity.
    double period() const;

private:
    friend class simple_exact_samples;
    initial_state start_;
    motion_regime regime_ = motion_regime::libration;
    long double w_ = 1.0L;
    long double k_ = 0.0L, kp_ = 1.0L;  // modulus and complementary modulus used by sn, cn
    long double scale_ = 1.0L;          // u = scale_ t + u0_
    long double u0_ = 0.0L;
    long double sign_ = 1.0L;           // direction of rotation / separatrix motion
    long double offset_ = 0.0L;         // multiple of 2 pi removed from phi0
    long double phi0r_ = 0.0L;          // phi0 reduced to (-pi, pi]
    long double kk_ = 1.0L;             // k for the velocity amplitude 2 k w
    std::optional<jacobi_elliptic> jac_;  // sn, cn, dn of the modulus k_
};

// One motion's states at equally spaced times t0, t0 + h, t0 + 2h, ... asked for one after
// another, across as many calls as the caller likes (an animation's chunks of frames): what
// simple_exact::at(span) computes for the same times, without starting afresh at every call.
// Away from the separatrix the harmonics of the motion's nome series step by fixed rotations
// (exact_series.hpp), the cheapest way; near it, where the series would need more than 32
// harmonics, the Jacobi functions step by their addition theorems in long double, anchored
// afresh by the Landen descent every 32 samples, and sooner wherever a bound on the steps'
// rounding (which grows as 1/dn near the top) would pass the angle's own rounding.
// The solution must outlive the sampler.
class simple_exact_samples {
public:
    // Beyond this many harmonics the addition theorems cost less (170 deg from rest takes 28).
    static constexpr std::size_t series_harmonics = 32;
    // `tail`: where the nome series is stepped, the harmonics it may leave out may add up to this
    // (rad); 0 keeps the angle to rounding. `max_harmonics`: the most the series may take (0:
    // always the addition theorems, for comparisons).
    simple_exact_samples(const simple_exact& e, long double h, double tail = 0.0,
                         std::size_t max_harmonics = series_harmonics);
    // The next sample; `t` is its time (t0 + i h to within the times' own rounding).
    state2 next(double t);
    // The next samples, at `times`, into the first two elements of each of `out`.
    template <class State>
    void fill(std::span<const double> times, std::span<State> out);
    // How the samples are made: the harmonics of the nome series stepped (away from the
    // separatrix), 0 where the Jacobi functions step by their addition theorems or each sample
    // is evaluated by itself.
    std::size_t harmonics() const {
        const auto* s = std::get_if<series_samples>(&steps_);
        return s ? s->harmonics() : 0;
    }
    const simple_exact& solution() const { return *e_; }
    // A bound on the angle's error from the harmonics left out (0 where none are).
    double truncation() const {
        const auto* s = std::get_if<series_samples>(&steps_);
        return s ? s->tail() : 0.0;
    }

private:
    // The Jacobi functions stepped by their addition theorems.
    struct theorem_steps {
        jacobi_values d{};                 // the step's values
        long double cd = 0.0L, sd = 0.0L;  // cn dn and sn dn of the step
        long double k2 = 0.0L, kp2 = 1.0L;
        jacobi_values j{};                 // the last sample's
        long double anchor_t = 0.0L;
        std::size_t count = 0;             // samples since the last anchor
        long double drift = 0.0L;          // a bound on phi's error since the last anchor
    };
    state2 next_by_theorems(theorem_steps& st, double t) const;
    const simple_exact* e_;
    long double h_ = 0.0L;
    // Each sample by itself (monostate), or one of the two ways of stepping.
    std::variant<std::monostate, theorem_steps, series_samples> steps_;
};

}  // namespace kyvadlo::sim
