// Default axis labels with a unit: "čas t [s]" or "čas t (s)", as the style's unit_brackets
// says. Every kind's default label with a unit is written through this one function, so one
// figure never mixes the two conventions.
#pragma once

#include "render/style.hpp"

#include <string>
#include <string_view>

namespace kyvadlo::scene {

// `name` (markup) with `unit` (markup) in the style's brackets; `name` alone for an empty unit.
std::string unit_label(std::string_view name, std::string_view unit, const render::style& st);

}  // namespace kyvadlo::scene
