// From a resolved scene to a described figure: what each panel shows decides what the
// simulation stage computes, and nothing more is computed.
#pragma once

#include "render/figure.hpp"
#include "scene/scene.hpp"

namespace kyvadlo::scene {

render::figure build_figure(const scene& sc);

namespace detail {
render::panel frame_of(const panel_spec& p);  // position, axes, title, legend
render::axis drawn_axis(const axis_spec& a);  // range, scale, ticks (kind and rule), label
// Samples along the x axis for curves of this panel: about one per 0.75 pt of its width.
int samples_for(const scene& sc, const panel_spec& p);
// Whether a legend of the panel would have an entry.
bool has_legend_entry(const render::panel& out);
}  // namespace detail

}  // namespace kyvadlo::scene
