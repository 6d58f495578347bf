// Model choice and physical parameters, in SI units, with validation.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace kyvadlo::sim {

enum class model_kind {
    linear,         // phi'' + w^2 phi = 0                      (thesis 3.1)
    linear_damped,  // phi'' + c phi' + w^2 phi = 0             (thesis 3.6), any c >= 0
    simple,         // phi'' + (g/l) sin phi = 0                (thesis 2.4)
    damped,         // phi'' + c phi' + (g/l) sin phi = 0       (thesis 2.13), any c >= 0
    double_pendulum, // the thesis's equations (5.17)
    driven,         // phi'' + c phi' + (g/l) sin phi = A cos(W t + psi), a periodic torque (sim/driven.hpp)
    linear_driven   // phi'' + c phi' + w^2 phi = A cos(W t + psi), in closed form (sim/linear_driven.hpp)
};

std::string_view to_string(model_kind k);
std::optional<model_kind> parse_model_kind(std::string_view name);
inline constexpr std::string_view model_kind_names = "linear, linear-damped, simple, damped, double";
// With the driven models, for the commands that take it (simulate, lyapunov, bifurcation).
inline constexpr std::string_view driven_model_kind_names = "linear, linear-damped, simple, damped, double, driven, linear-driven";

// Every model's parameters. Single-pendulum models read l, g, c; the double pendulum reads
// m1, m2, l1, l2, g.
struct model {
    model_kind kind = model_kind::simple;
    double l = 1.0;   // rod length, m (> 0)
    double g = 9.8;   // gravitational acceleration, m/s^2 (> 0)
    double c = 0.0;   // damping coefficient, 1/s (>= 0; only linear-damped and damped)
    double m1 = 1.0;  // upper bob mass, kg (> 0)
    double m2 = 1.0;  // lower bob mass, kg (> 0)
    double l1 = 1.0;  // upper rod length, m (> 0)
    double l2 = 1.0;  // lower rod length, m (> 0)
    // The driven models' torque per m l^2, A cos(W t + psi): only they read them.
    double drive = 0.0;              // A, 1/s^2 (>= 0)
    double omega_drive = 1.0;        // W, rad/s (> 0)
    double drive_phase = 0.0;        // psi, rad

    bool is_double() const { return kind == model_kind::double_pendulum; }
    bool is_damped() const { return kind == model_kind::linear_damped || kind == model_kind::damped || is_driven(); }
    // Driven by a periodic torque: the nonlinear driven model or its linear counterpart.
    bool is_driven() const { return kind == model_kind::driven || kind == model_kind::linear_driven; }
    bool has_closed_form() const {
        return kind == model_kind::linear || kind == model_kind::linear_damped || kind == model_kind::simple ||
               kind == model_kind::linear_driven;
    }
    // Angular frequency of small oscillations, w = sqrt(g/l), 1/s (single pendulum models).
    double omega() const;
    // A time scale of the motion, s: 2 pi / w, or for the double pendulum 2 pi sqrt(min(l1,l2)/g).
    double time_scale() const;
};

// Initial state. Angles in rad from the downward vertical, angular velocities in rad/s.
struct initial_state {
    double phi0 = 0.0;
    double dphi0 = 0.0;
    double gamma0 = 0.0;   // double pendulum only
    double dgamma0 = 0.0;  // double pendulum only
};

// The ranges in which every command's numbers stay finite and keep full precision (see
// docs/numerics.md, "Ranges"): squared rates (g/l, g/l1, g/l2, c times a rate, dphi0^2) and
// energies from 2^-1020 to 2^1020, rates themselves up to 2^510. Beyond them a rate's square,
// an energy or the slow root w^2/c of strong damping would overflow or underflow.
inline constexpr double rate2_min = 0x1p-1020;  // 1/s^2
inline constexpr double rate2_max = 0x1p1020;   // 1/s^2
inline constexpr double rate_max = 0x1p510;     // 1/s

// Throws value_error naming the first parameter that is not allowed for this model: each on its
// own, and in the combinations above (g with l, c with g/l).
void validate(const model& m);
void validate(const initial_state& s);
// Both, and the state with the model: the largest rate the motion reaches (from dphi0, and
// from w and the energy) and the damping term c times it stay within the ranges.
void validate(const model& m, const initial_state& s);

}  // namespace kyvadlo::sim
