// Panel settings that are allowed but likely mistakes, found from the panel's table as written
// (where the value came from matters: a bare number or a unit). Each is a warning naming
// file:line:column in p.warnings; the render goes on.
#pragma once

#include "render/figure.hpp"
#include "scene/scene.hpp"

#include <toml++/toml.h>

#include <string>
#include <vector>

namespace kyvadlo::scene {

// A labelled curve in a panel without `legend` (the label is drawn nowhere), and an angle axis
// with degree ticks whose range is bare numbers beyond a turn (radians, where degrees were
// likely meant). `has_legend_key`: the kind takes `legend`.
void warn_panel_table(const toml::table& t, const std::string& file, const std::string& context, bool has_legend_key, panel_spec& p);

// A curve that does not show whole on the panel's axes `out` (their final ranges): its samples
// at or below zero on a log axis, which it cannot show, and, when more than
// curve_outside_share of them, its samples within the x range but beyond the y range (the x
// range is the window the scene chose to show; a curve cut off at the top or bottom is lost). `where` is the curve's
// table, `name` the curve as a message names it, `raw` its samples as computed or read.
inline constexpr double curve_outside_share = 0.03;
void warn_curve_loss(const file_loc& where, const std::string& name, const render::polyline& raw, const render::panel& out,
                     std::vector<std::string>& warnings);

}  // namespace kyvadlo::scene
