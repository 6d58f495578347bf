// What the driven pendulum's panel kinds (stroboscope, bifurcation) share: their keys for the
// transient, the points and the tolerance, read into sim::stroboscope_options, and the look of
// their points.
#pragma once

#include "render/figure.hpp"
#include "scene/keys.hpp"
#include "scene/toml_reader.hpp"
#include "sim/driven.hpp"

#include <array>
#include <vector>

namespace kyvadlo::scene::panels {

key_decl transient_key();
key_decl driven_tol_key();
key_decl points_key(long long def);
// transient, points and tol of a driven panel.
sim::stroboscope_options read_stroboscope_options(const table_reader& r, long long default_points);
// A [phi0, dphi0] pair (rad, rad/s).
std::array<double, 2> read_driven_start(const table_reader& r, const toml::node& e, std::string_view key);
// Points as small dots, one series.
render::line_layer dots(std::vector<render::point> pts, int series);
// The work of `runs` stroboscopes of the scene's model, for the scene's step limit.
double stroboscope_work(const sim::model& m, const sim::stroboscope_options& o, double runs);

}  // namespace kyvadlo::scene::panels
