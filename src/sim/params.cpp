#include "sim/params.hpp"

#include "core/error.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::sim {

std::string_view to_string(model_kind k) {
    switch (k) {
    case model_kind::linear: return "linear";
    case model_kind::linear_damped: return "linear-damped";
    case model_kind::simple: return "simple";
    case model_kind::damped: return "damped";
    case model_kind::double_pendulum: return "double";
    case model_kind::driven: return "driven";
    case model_kind::linear_driven: return "linear-driven";
    }
    return "?";
}

std::optional<model_kind> parse_model_kind(std::string_view name) {
    for (auto k : {model_kind::linear, model_kind::linear_damped, model_kind::simple,
                   model_kind::damped, model_kind::double_pendulum, model_kind::driven, model_kind::linear_driven})
        if (to_string(k) == name) return k;
    return std::nullopt;
}

double model::omega() const { return std::sqrt(g / l); }

double model::time_scale() const {
    const double len = is_double() ? std::fmin(l1, l2) : l;
    return 2.0 * std::numbers::pi * std::sqrt(len / g);
}

namespace {

// Normal, not subnormal: a subnormal parameter has lost its precision, and its reciprocal
// overflows.
void require_positive(std::string_view name, double v, std::string_view unit) {
    if (!(std::isfinite(v) && v >= std::numeric_limits<double>::min()))
        throw value_error(std::string(name), fmt::format("{}", v),
                          fmt::format("a finite number > 0, from 2.23e-308 ({})", unit));
}

void require_finite(std::string_view name, double v, std::string_view unit) {
    if (!std::isfinite(v))
        throw value_error(std::string(name), fmt::format("{}", v),
                          fmt::format("a finite number ({})", unit));
}

// A ratio as text, also where it overflows or underflows a double (then from the logarithms).
std::string ratio_text(double num, double den) {
    const double r = num / den;
    if (std::isnormal(r)) return fmt::format("{:.3g}", r);
    return fmt::format("about 1e{:.0f}", std::log10(num) - std::log10(den));
}

// A bound on an option as text, moved inwards by 1 % so that the printed value itself passes.
std::string bound_text(double v, bool upper) { return fmt::format("{:.3g}", upper ? 0.99 * v : 1.01 * v); }

// g / len, a squared rate, within [rate2_min, rate2_max]; else an error naming g or the length,
// whichever lies further from 1 (the likelier slip), with the range that works for it given the
// other.
void require_rate2(double g, std::string_view len_name, double len) {
    const double w2 = g / len;
    if (w2 >= rate2_min && w2 <= rate2_max) return;
    const bool high = w2 > rate2_max;
    const std::string why = fmt::format("g/{} from {:.3g} to {:.3g} 1/s^2, where the rates' squares and the "
                                        "energies stay normal doubles (here {})",
                                        len_name, rate2_min, rate2_max, ratio_text(g, len));
    if (std::fabs(std::log(g)) >= std::fabs(std::log(len)))
        throw value_error("g", fmt::format("{}", g),
                          fmt::format("{}; with {} = {} m, g {} {} m/s^2", why, len_name, len, high ? "up to" : "from",
                                      bound_text(high ? rate2_max * len : rate2_min * len, high)));
    throw value_error(std::string(len_name), fmt::format("{}", len),
                      fmt::format("{}; with g = {} m/s^2, {} {} {} m", why, g, len_name, high ? "from" : "up to",
                                  bound_text(high ? g / rate2_max : g / rate2_min, !high)));
}

// The damping c with a largest rate vmax (1/s) of the motion: c vmax, the damping term, and
// the slow root w2/c of strong damping stay within the squared rates' range.
void require_damping(const model& m, double vmax, std::string_view rate_what) {
    if (m.c == 0.0) return;
    if (m.c < std::numeric_limits<double>::min())
        throw value_error("c", fmt::format("{}", m.c),
                          "0, or from 2.23e-308 1/s (a subnormal damping is lost in the trace's rounding)");
    const double w2 = m.g / m.l;
    const double by_root = w2 / rate2_min, by_term = rate2_max / vmax;
    if (m.c <= by_root && m.c <= by_term) return;
    throw value_error(
        "c", fmt::format("{}", m.c),
        by_root < by_term
            ? fmt::format("up to {} 1/s for g/l = {:.3g} 1/s^2 (the slow root g/(l c) of strong damping "
                          "would be below {:.3g} 1/s)",
                          bound_text(by_root, true), w2, rate2_min)
            : fmt::format("up to {} 1/s with {} {:.3g} rad/s (the damping term c dphi must stay below "
                          "{:.3g} rad/s^2)",
                          bound_text(by_term, true), rate_what, vmax, rate2_max));
}

// Past 1e6 rad (160 000 turns) a double keeps less than 1e-10 rad of an angle's last turn,
// which no reduction modulo 2 pi can give back: the motion would start from another angle.
void require_angle(std::string_view name, double v) {
    if (!(std::fabs(v) <= 1e6))
        throw value_error(std::string(name), fmt::format("{}", v),
                          "an angle with |x| up to 1e6 rad (5.7e7 deg): beyond it a double keeps less than "
                          "1e-10 rad of the angle's last turn; give it modulo 360 deg");
}

void require_rate(std::string_view name, double v) {
    if (!(std::fabs(v) <= rate_max))
        throw value_error(std::string(name), fmt::format("{}", v),
                          fmt::format("|{}| up to {} rad/s (its square, in the energy, must stay finite)", name,
                                      bound_text(rate_max, true)));
}

// The double pendulum's energies are in joules: (m1 + m2) g max(l1, l2), the potential's scale,
// stays within the range (named by the heavier mass, which sets it). Formed in long double, whose
// range holds any product of three doubles.
void require_mass_scale(const model& m) {
    const long double e = (static_cast<long double>(m.m1) + m.m2) * m.g * std::fmax(m.l1, m.l2);
    const bool first = m.m1 >= m.m2;
    // The Jacobian's derivative of the equations squares their denominator 2 (m1 + m2 sin^2),
    // which is of the smaller mass's size: 2^-500 of the larger keeps that square normal.
    const double ratio = first ? m.m1 / m.m2 : m.m2 / m.m1;
    if (!(ratio <= 0x1p500))
        throw value_error(first ? "m2" : "m1", fmt::format("{}", first ? m.m2 : m.m1),
                          fmt::format("m1/m2 from {:.3g} to {:.3g}", 1.01 * 0x1p-500, 0.99 * 0x1p500));
    // The same for the lengths, which the denominator l1 D carries.
    const bool upper = m.l1 >= m.l2;
    if (!((upper ? m.l1 / m.l2 : m.l2 / m.l1) <= 0x1p500))
        throw value_error(upper ? "l2" : "l1", fmt::format("{}", upper ? m.l2 : m.l1),
                          fmt::format("l1/l2 from {:.3g} to {:.3g}", 1.01 * 0x1p-500, 0.99 * 0x1p500));
    if (!(e >= rate2_min && e <= rate2_max))
        throw value_error(first ? "m1" : "m2", fmt::format("{}", first ? m.m1 : m.m2),
                      fmt::format("masses whose energy scale (m1 + m2) g max(l1, l2) lies from {:.3g} to {:.3g} J "
                                  "(here about 1e{:.0f} J)",
                                  rate2_min, rate2_max, static_cast<double>(std::log10(e))));
    // energy() forms the moments of inertia (m1 + m2) l1^2, m2 l2^2 before the rates' squares.
    const long double inertia = (static_cast<long double>(m.m1) + m.m2) * std::fmax(m.l1, m.l2) * std::fmax(m.l1, m.l2);
    if (!(inertia <= rate2_max))
        throw value_error(first ? "m1" : "m2", fmt::format("{}", first ? m.m1 : m.m2),
                          fmt::format("masses whose moment of inertia (m1 + m2) max(l1, l2)^2 is up to {:.3g} kg m^2",
                                      rate2_max));
    // The fast normal mode's W^2 is below the sum of both, (1 + m2/m1) g (1/l1 + 1/l2).
    const long double sum = (1.0L + static_cast<long double>(m.m2) / m.m1) * m.g * (1.0L / m.l1 + 1.0L / m.l2);
    if (sum > rate2_max)
        throw value_error("m2", fmt::format("{}", m.m2),
                          fmt::format("m2/m1 up to {} for these g, l1, l2 (the fast normal mode's W^2, below "
                                      "(1 + m2/m1) g (1/l1 + 1/l2), up to {:.3g} 1/s^2)",
                                      bound_text(static_cast<double>(rate2_max / (m.g * (1.0L / m.l1 + 1.0L / m.l2))), true),
                                      rate2_max));
}

// ... and the kinetic energy's, (m1 + m2) max(l1, l2)^2 v^2 for the larger start rate v (or the
// rate sqrt(g/l) the fall gives), with l v^2, the equations' centripetal terms.
void require_motion_scale(const model& m, const initial_state& s) {
    const long double L = std::fmax(m.l1, m.l2);
    const long double v = std::fmax(std::fmax(std::fabs(s.dphi0), std::fabs(s.dgamma0)),
                                    std::sqrt(m.g / std::fmin(m.l1, m.l2)));
    const long double e = (static_cast<long double>(m.m1) + m.m2) * L * L * v * v;
    if (e <= rate2_max && L * v * v <= rate2_max) return;
    const double start = std::fmax(std::fabs(s.dphi0), std::fabs(s.dgamma0));
    const bool first = std::fabs(s.dphi0) >= std::fabs(s.dgamma0), longer = m.l1 >= m.l2;
    if (start < v)  // the fall's own rate: the arms' lengths set it
        throw value_error(longer ? "l1" : "l2", fmt::format("{}", longer ? m.l1 : m.l2),
                          fmt::format("lengths whose kinetic energy scale (m1 + m2) max(l1, l2)^2 g/min(l1, l2) and "
                                      "max(l1, l2) g/min(l1, l2) stay below {:.3g} (J and m/s^2)",
                                      rate2_max));
    throw value_error(first ? "dphi0" : "dgamma0", fmt::format("{}", first ? s.dphi0 : s.dgamma0),
                      fmt::format("rates whose kinetic energy scale (m1 + m2) max(l1, l2)^2 v^2 and l v^2 stay "
                                  "below {:.3g} (J and m/s^2)",
                                  rate2_max));
}

// The drive's amplitude, frequency and phase: only the driven model has one. The amplitude is
// an angular acceleration like g/l, so it shares that range; its frequency is a rate.
void validate_drive(const model& m) {
    if (!m.is_driven()) {
        if (m.drive != 0.0)
            throw value_error("drive", fmt::format("{}", m.drive),
                              fmt::format("0 for the {} model; a drive needs the driven or linear-driven model", to_string(m.kind)));
        return;
    }
    if (!(std::isfinite(m.drive) && m.drive >= 0.0 && m.drive <= rate2_max))
        throw value_error("drive", fmt::format("{}", m.drive), fmt::format("a number from 0 to {:.3g} 1/s^2", rate2_max));
    if (!(std::isfinite(m.omega_drive) && m.omega_drive >= std::sqrt(rate2_min) && m.omega_drive <= rate_max))
        throw value_error("omega-drive", fmt::format("{}", m.omega_drive),
                          fmt::format("a rate from {:.3g} to {:.3g} rad/s", std::sqrt(rate2_min), rate_max));
    require_angle("drive-phase", m.drive_phase);
}

}  // namespace

void validate(const model& m) {
    require_positive("g", m.g, "m/s^2");
    if (m.is_double()) {
        require_positive("m1", m.m1, "kg");
        require_positive("m2", m.m2, "kg");
        require_positive("l1", m.l1, "m");
        require_positive("l2", m.l2, "m");
        require_rate2(m.g, "l1", m.l1);
        require_rate2(m.g, "l2", m.l2);
        require_mass_scale(m);
    } else {
        require_positive("l", m.l, "m");
        require_rate2(m.g, "l", m.l);
    }
    if (!(std::isfinite(m.c) && m.c >= 0.0))
        throw value_error("c", fmt::format("{}", m.c), "a finite number >= 0 (1/s)");
    if (m.c > 0.0 && !m.is_damped())
        throw value_error("c", fmt::format("{}", m.c),
                          fmt::format("0 for the {} model; damping needs linear-damped or damped",
                                      to_string(m.kind)));
    validate_drive(m);
    // At rest the rate reaches 2 w (over the top) or w (linear, from phi0 = 1).
    if (m.is_damped()) require_damping(m, 2.0 * m.omega(), "a rate up to 2 sqrt(g/l) =");
}

void validate(const initial_state& s) {
    require_finite("phi0", s.phi0, "rad");
    require_finite("dphi0", s.dphi0, "rad/s");
    require_finite("gamma0", s.gamma0, "rad");
    require_finite("dgamma0", s.dgamma0, "rad/s");
    require_angle("phi0", s.phi0);
    require_angle("gamma0", s.gamma0);
}

void validate(const model& m, const initial_state& s) {
    validate(m);
    validate(s);
    require_rate("dphi0", s.dphi0);
    if (m.is_double()) {
        require_rate("dgamma0", s.dgamma0);
        require_motion_scale(m, s);
        return;
    }
    const double w2 = m.g / m.l, w = std::sqrt(w2);
    const bool linear = m.kind == model_kind::linear || m.kind == model_kind::linear_damped;
    // The linear models' rate and energy grow with phi0 without bound: w |phi0| is a rate.
    if (linear && !(w * std::fabs(s.phi0) <= rate_max))
        throw value_error("phi0", fmt::format("{}", s.phi0),
                          fmt::format("|phi0| up to {} rad for g/l = {:.3g} 1/s^2 (the linear models' rate w phi0 "
                                      "up to {:.3g} rad/s)",
                                      bound_text(rate_max / w, true), w2, rate_max));
    // The energy bounds the rate: dphi^2 <= dphi0^2 + 4 w^2 (or + w^2 phi0^2, linear); each term
    // is below 2^1020, so the sum is finite.
    const double vmax = std::sqrt(s.dphi0 * s.dphi0 + (linear ? w2 * s.phi0 * s.phi0 : 4.0 * w2));
    require_damping(m, std::fmax(vmax, 2.0 * w), "this start's rate up to");
}

}  // namespace kyvadlo::sim
