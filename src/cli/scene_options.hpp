// How every command reads scene files: the language and style it was given, styles looked up
// in the installed style folder. The one place that builds scene::parse_options for a command.
#pragma once

#include "scene/scene.hpp"

#include <string>

namespace kyvadlo::cli {

scene::parse_options scene_options(const std::string& lang, const std::string& style);

}  // namespace kyvadlo::cli
