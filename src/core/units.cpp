#include "core/units.hpp"

#include "core/error.hpp"
#include "core/quote.hpp"

#include <array>
#include <span>
#include <charconv>
#include <cmath>
#include <numbers>
#include <utility>

#include <fmt/format.h>

namespace kyvadlo {
namespace {

struct unit_factor {
    std::string_view name;
    double factor;
};

constexpr double deg = std::numbers::pi / 180.0;

// The first entry of each list is the SI unit that a bare number means.
std::span<const unit_factor> units_of(quantity q) {
    static constexpr std::array angle{unit_factor{"rad", 1.0}, unit_factor{"deg", deg},
                                      unit_factor{"°", deg}};
    static constexpr std::array angular_velocity{unit_factor{"rad/s", 1.0},
                                                 unit_factor{"deg/s", deg}};
    static constexpr std::array length{unit_factor{"m", 1.0}, unit_factor{"cm", 1e-2},
                                       unit_factor{"mm", 1e-3}, unit_factor{"km", 1e3}};
    static constexpr std::array time{unit_factor{"s", 1.0}, unit_factor{"ms", 1e-3},
                                     unit_factor{"min", 60.0}};
    static constexpr std::array mass{unit_factor{"kg", 1.0}, unit_factor{"g", 1e-3}};
    static constexpr std::array acceleration{unit_factor{"m/s^2", 1.0},
                                             unit_factor{"m/s2", 1.0}};
    static constexpr std::array rate{unit_factor{"1/s", 1.0}, unit_factor{"/s", 1.0}, unit_factor{"s^-1", 1.0}};
    static constexpr std::array page_length{unit_factor{"pt", 1.0}, unit_factor{"mm", 72.0 / 25.4},
                                            unit_factor{"cm", 72.0 / 2.54}, unit_factor{"in", 72.0}};
    static constexpr std::array resolution{unit_factor{"dpi", 1.0}};
    switch (q) {
    case quantity::angle: return angle;
    case quantity::angular_velocity: return angular_velocity;
    case quantity::length: return length;
    case quantity::time: return time;
    case quantity::mass: return mass;
    case quantity::acceleration: return acceleration;
    case quantity::rate: return rate;
    case quantity::page_length: return page_length;
    case quantity::resolution: return resolution;
    case quantity::plain: return {};
    }
    return {};
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

// Reads a leading floating-point number; returns the count of characters used (0: none).
std::size_t read_number(std::string_view s, double& value) {
    std::size_t start = (!s.empty() && s.front() == '+') ? 1 : 0;
    auto [ptr, ec] = std::from_chars(s.data() + start, s.data() + s.size(), value);
    if (ec != std::errc{}) return 0;
    return static_cast<std::size_t>(ptr - s.data());
}

[[noreturn]] void fail(std::string_view text, quantity q, std::string_view why) {
    throw usage_error(fmt::format("'{}' {}; expected a number{}", quote_input(text), why,
                                  q == quantity::plain
                                      ? std::string{}
                                      : fmt::format(" with an optional unit ({}; {})", allowed_units(q), bare_number_meaning(q))));
}

}  // namespace

constexpr std::array physical{quantity::time, quantity::angle, quantity::angular_velocity, quantity::length,
                               quantity::mass, quantity::acceleration, quantity::rate};

std::optional<named_unit> find_unit(std::string_view name) {
    for (quantity q : physical)
        for (const auto& u : units_of(q))
            if (u.name == name) return named_unit{q, u.factor};
    return std::nullopt;
}

std::string physical_unit_names() {
    std::string out;
    for (quantity q : physical)
        for (const auto& u : units_of(q)) out += (out.empty() ? "" : ", ") + std::string(u.name);
    return out;
}

std::string allowed_units(quantity q) {
    std::string out;
    for (const auto& u : units_of(q)) {
        if (!out.empty()) out += ", ";
        out += u.name;
    }
    if (q == quantity::angle) out += ", pi (as in pi/2, 3pi)";
    if (out.empty()) out = "no unit";
    return out;
}

std::vector<std::string> unit_names(quantity q) {
    std::vector<std::string> out;
    for (const auto& u : units_of(q)) out.emplace_back(u.name);
    return out;
}

std::string_view bare_unit(quantity q) {
    const auto u = units_of(q);
    return u.empty() ? std::string_view{} : u.front().name;
}

std::string bare_number_meaning(quantity q) {
    return q == quantity::plain ? std::string{} : fmt::format("a bare number is {}", bare_unit(q));
}

double parse_quantity(std::string_view text, quantity q) {
    const std::string_view s = trim(text);
    if (s.empty()) fail(text, q, "is empty");

    double value = 1.0;
    std::size_t pos = read_number(s, value);
    // A sign in front of "pi" ("-pi/2") is not consumed by from_chars.
    if (pos == 0 && (s.front() == '-' || s.front() == '+') && s.substr(1).starts_with("pi")) {
        value = s.front() == '-' ? -1.0 : 1.0;
        pos = 1;
    } else if (pos == 0 && !s.starts_with("pi")) {
        fail(text, q, "is not a number");
    }
    std::string_view rest = trim(s.substr(pos));

    if (q == quantity::angle && rest.starts_with("pi")) {
        value *= std::numbers::pi;
        rest = trim(rest.substr(2));
        if (rest.starts_with('/')) {
            double denom = 0.0;
            const std::size_t used = read_number(rest.substr(1), denom);
            if (used == 0 || denom == 0.0) fail(text, q, "has a bad denominator after pi/");
            value /= denom;
            rest = trim(rest.substr(1 + used));
        }
        if (!rest.empty()) fail(text, q, "has text after the multiple of pi");
    } else if (!rest.empty()) {
        bool known = false;
        for (const auto& u : units_of(q)) {
            if (rest == u.name) {
                value *= u.factor;
                known = true;
                break;
            }
        }
        if (!known) fail(text, q, fmt::format("has an unknown unit '{}'", rest));
    }
    if (!std::isfinite(value)) fail(text, q, "is not finite");
    return value;
}

}  // namespace kyvadlo
