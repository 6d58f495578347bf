// From a resolved scene to a described figure: what each panel shows decides what the
// simulation stage computes, and nothing more is computed.
#pragma once

#include "render/figure.hpp"
#include "scene/scene.hpp"
#include "sim/flip_map.hpp"

namespace kyvadlo::scene {

render::figure build_figure(const scene& sc);

// The figure of a computed flip map (for kyvadlo flipmap): log10 of the flip time in units of
// sqrt(l1/g) as a heat map; starts that do not flip before t_max are left white.
render::figure flip_map_figure(const sim::flip_map& fm, const sim::model& m, double t_max, const std::string& lang,
                               double width_pt, double height_pt);

namespace detail {
render::panel frame_of(const panel_spec& p);  // position, axes, title, legend
void build_flip_map(const scene& sc, const panel_spec& p, render::panel& out, render::figure& fig);
// Samples along the x axis for curves of this panel: about one per 0.75 pt of its width.
int samples_for(const scene& sc, const panel_spec& p);
// Whether a legend of the panel would have an entry.
bool has_legend_entry(const render::panel& out);
}  // namespace detail

}  // namespace kyvadlo::scene
