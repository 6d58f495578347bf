#include "scene/build_figure.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "scene/page_text.hpp"
#include "scene/panels/panel_unit.hpp"

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace detail {

render::panel frame_of(const panel_spec& p) {
    render::panel out;
    out.left = p.position[0];
    out.top = p.position[1];
    out.width = p.position[2];
    out.height = p.position[3];
    out.x = {p.x.min, p.x.max, p.x.scale, p.x.ticks, p.x.label};
    out.y = {p.y.min, p.y.max, p.y.scale, p.y.ticks, p.y.label};
    out.title = p.title;
    out.legend = p.legend;
    return out;
}

int samples_for(const scene& sc, const panel_spec& p) {
    return std::clamp(int(sc.width_pt * p.position[2] / 0.75), 100, 4000);
}

}  // namespace detail

render::figure build_figure(const scene& sc) {
    using namespace detail;
    render::figure fig;
    fig.width_pt = sc.width_pt;
    fig.height_pt = sc.height_pt;
    for (const auto& p : sc.panels) {
        render::panel out = frame_of(p);
        const auto& unit = unit_of(p.kind);
        if (!unit.build)
            throw usage_error(fmt::format("{}: an animation panel is drawn frame by frame (render the scene as a video)", p.loc.str()));
        unit.build(sc, p, out, fig);
        fig.panels.push_back(std::move(out));
    }
    add_fixed_page(sc, fig);
    return fig;
}

}  // namespace kyvadlo::scene
