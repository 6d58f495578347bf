#include "scene/build_figure.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "scene/panels/annotations.hpp"
#include "scene/page_text.hpp"
#include "scene/panels/panel_unit.hpp"
#include "scene/panel_letters.hpp"

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace detail {

render::axis drawn_axis(const axis_spec& a) { return {a.min, a.max, a.scale, a.ticks, a.label, a.rule}; }

render::panel frame_of(const panel_spec& p) {
    render::panel out;
    out.left = p.position[0];
    out.top = p.position[1];
    out.width = p.position[2];
    out.height = p.position[3];
    out.x = drawn_axis(p.x);
    out.y = drawn_axis(p.y);
    out.title = p.title;
    out.legend = p.legend;
    return out;
}

int samples_for(const scene& sc, const panel_spec& p) {
    return std::clamp(int(sc.width_pt * p.position[2] / 0.75), 100, 4000);
}

bool has_legend_entry(const render::panel& out) {
    for (const auto& l : out.layers) {
        if (const auto* ll = std::get_if<render::line_layer>(&l.content); ll && !ll->legend.empty()) return true;
        if (const auto* cl = std::get_if<render::contour_layer>(&l.content); cl && !cl->legend.empty()) return true;
        if (const auto* sl = std::get_if<render::span_layer>(&l.content); sl && !sl->legend.empty()) return true;
    }
    return false;
}

}  // namespace detail

render::figure build_figure(const scene& sc) {
    using namespace detail;
    render::figure fig;
    fig.width_pt = sc.width_pt;
    fig.height_pt = sc.height_pt;
    for (const auto& p : sc.panels) {
        render::panel out = frame_of(p);
        const auto& unit = *p.unit;
        if (!unit.build)
            throw usage_error(fmt::format("{}: an animation panel is drawn frame by frame (render the scene as a video)", p.loc.str()));
        unit.build(sc, p, out, fig);
        panels::add_annotations(p, out, fig);
        if (p.legend != render::panel::legend_pos::none && !has_legend_entry(out))
            fig.warnings.push_back(fmt::format("{}: legend: the panel has no labelled curve, so no legend is drawn (give its curves a label)",
                                               p.legend_loc.str()));
        fig.panels.push_back(std::move(out));
    }
    if (sc.panel_letters) {
        std::vector<std::array<double, 4>> boxes;
        for (const auto& p : sc.panels) boxes.push_back(p.position);
        const auto letters = panel_letters(boxes);
        for (std::size_t i = 0; i < fig.panels.size(); ++i) fig.panels[i].letter = letters[i];
    }
    add_fixed_page(sc, fig);
    return fig;
}

}  // namespace kyvadlo::scene
