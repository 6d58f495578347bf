// Parsing of physical quantities written with units ("170deg", "15cm", "pi/2").
// Every value is returned in SI: radians, rad/s, metres, seconds, kilograms, m/s^2, 1/s.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo {

enum class quantity {
    angle,             // rad (default), deg, °; also multiples of pi: "pi/2", "3pi", "-2pi"
    angular_velocity,  // rad/s (default), deg/s
    length,            // m (default), cm, mm, km
    time,              // s (default), ms, min
    mass,              // kg (default), g
    acceleration,      // m/s^2 (default), also written m/s2
    rate,              // 1/s (default): damping coefficients
    page_length,       // pt (default), mm, cm, in: page and font sizes
    resolution,        // dpi (default)
    plain              // a bare number, no unit allowed
};

// The units accepted for a quantity, for error messages: "rad, deg, °, pi".
std::string allowed_units(quantity q);
// Their names alone: "rad", "deg", "°" (angles are also written as multiples of "pi").
std::vector<std::string> unit_names(quantity q);
// What a bare number means, for error messages: "a bare number is pt" ("" for plain numbers).
std::string bare_number_meaning(quantity q);
// The unit a bare number is in: "rad", "pt"; "" for plain numbers.
std::string_view bare_unit(quantity q);

// A unit by its name ("s", "deg", "rad/s"): its quantity and its factor to SI. Physical
// quantities only (not page lengths or resolutions); nullopt for a name none of them has.
struct named_unit {
    quantity q;
    double factor;
};
std::optional<named_unit> find_unit(std::string_view name);
// The names find_unit knows, for messages: "rad, deg, °, rad/s, ...".
std::string physical_unit_names();

// Parses text as a quantity of kind q and returns its SI value. A bare number is SI.
// Throws usage_error("...") naming the text and the allowed units; the caller adds where.
double parse_quantity(std::string_view text, quantity q);

}  // namespace kyvadlo
