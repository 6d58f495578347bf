#include "scene/panels/rig_fit.hpp"

#include "render/draw.hpp"
#include "render/text.hpp"
#include "sim/models.hpp"

#include <cairo.h>

#include <algorithm>

namespace kyvadlo::scene::panels {

void fit_rig_area(const scene& sc, panel_plan& pp, const motion_options&, const std::vector<sim::motion>& motions) {
    render::figure fig;
    fig.width_pt = sc.width_pt;
    fig.height_pt = sc.height_pt;
    render::panel one;
    const auto& pos = pp.spec->position;
    one.left = pos[0], one.top = pos[1], one.width = pos[2], one.height = pos[3];
    one.title = pp.note.empty() ? pp.spec->title : pp.spec->title + "\n" + pp.note;
    one.frame = false;
    fig.panels.push_back(one);
    const render::rect area = render::lay_out_figure(fig, sc.style).plots.at(0);
    pp.area_w_pt = area.w;
    pp.area_h_pt = area.h;
    pp.overlay_pt = sc.style.overlay_font_size_pt;
    if (!has_overlay(pp)) return;
    const sim::motion& mo = motions[pp.first_motion];
    const double e = sim::energy(pp.m, mo.at_frame ? mo.at_frame(0) : mo.start);
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(surface);
    // The widest line, with room for a digit more.
    const auto widest = [&](double size) {
        const render::font f{sc.style.font_family, size};
        double w = 0;
        for (const auto& line : overlay_lines(pp, e)) w = std::max(w, render::measure_text(cr, line, f).width + size);
        return w;
    };
    // On a panel narrower than the lines, the energy's model goes on a line of its own, and only
    // where that is not enough does the text get smaller.
    const double room = 0.92 * pp.area_w_pt;
    pp.overlay_w_pt = widest(pp.overlay_pt);
    if (pp.overlay_w_pt > room && pp.show_energy) {
        pp.model_apart = true;
        pp.overlay_w_pt = widest(pp.overlay_pt);
    }
    if (pp.overlay_w_pt > room) {
        pp.overlay_pt *= room / pp.overlay_w_pt;
        pp.overlay_w_pt = widest(pp.overlay_pt);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
}

void widen_rig_box(const panel_plan& pp, const motion_options&, const sim::state4& x, std::array<double, 4>& b) {
    for (const auto q : {bob1(pp.m, x), pp.m.is_double() ? bob2(pp.m, x) : bob1(pp.m, x)})
        b = {std::min(b[0], q.x), std::max(b[1], q.x), std::min(b[2], q.y), std::max(b[3], q.y)};
}

}  // namespace kyvadlo::scene::panels
