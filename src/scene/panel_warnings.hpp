// Panel settings that are allowed but likely mistakes, found from the panel's table as written
// (where the value came from matters: a bare number or a unit). Each is a warning naming
// file:line:column in p.warnings; the render goes on.
#pragma once

#include "scene/scene.hpp"

#include <toml++/toml.h>

#include <string>

namespace kyvadlo::scene {

// A labelled curve in a panel without `legend` (the label is drawn nowhere), and an angle axis
// with degree ticks whose range is bare numbers beyond a turn (radians, where degrees were
// likely meant). `has_legend_key`: the kind takes `legend`.
void warn_panel_table(const toml::table& t, const std::string& file, const std::string& context, bool has_legend_key, panel_spec& p);

}  // namespace kyvadlo::scene
