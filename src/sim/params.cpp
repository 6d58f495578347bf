#include "sim/params.hpp"

#include "core/error.hpp"

#include <cmath>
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
    }
    return "?";
}

std::optional<model_kind> parse_model_kind(std::string_view name) {
    for (auto k : {model_kind::linear, model_kind::linear_damped, model_kind::simple,
                   model_kind::damped, model_kind::double_pendulum})
        if (to_string(k) == name) return k;
    return std::nullopt;
}

double model::omega() const { return std::sqrt(g / l); }

double model::time_scale() const {
    const double len = is_double() ? std::fmin(l1, l2) : l;
    return 2.0 * std::numbers::pi * std::sqrt(len / g);
}

namespace {

void require_positive(std::string_view name, double v, std::string_view unit) {
    if (!(std::isfinite(v) && v > 0.0))
        throw value_error(std::string(name), fmt::format("{}", v),
                          fmt::format("a finite number > 0 ({})", unit));
}

void require_finite(std::string_view name, double v, std::string_view unit) {
    if (!std::isfinite(v))
        throw value_error(std::string(name), fmt::format("{}", v),
                          fmt::format("a finite number ({})", unit));
}

}  // namespace

void validate(const model& m) {
    require_positive("g", m.g, "m/s^2");
    if (m.is_double()) {
        require_positive("m1", m.m1, "kg");
        require_positive("m2", m.m2, "kg");
        require_positive("l1", m.l1, "m");
        require_positive("l2", m.l2, "m");
    } else {
        require_positive("l", m.l, "m");
    }
    if (!(std::isfinite(m.c) && m.c >= 0.0))
        throw value_error("c", fmt::format("{}", m.c), "a finite number >= 0 (1/s)");
    if (m.c > 0.0 && !m.is_damped())
        throw value_error("c", fmt::format("{}", m.c),
                          fmt::format("0 for the {} model; damping needs linear-damped or damped",
                                      to_string(m.kind)));
}

void validate(const initial_state& s) {
    require_finite("phi0", s.phi0, "rad");
    require_finite("dphi0", s.dphi0, "rad/s");
    require_finite("gamma0", s.gamma0, "rad");
    require_finite("dgamma0", s.dgamma0, "rad/s");
}

}  // namespace kyvadlo::sim
