// What a figure draws on the page outside its panels: its title, placed texts and a cover.
#include "render/draw_parts.hpp"
#include "render/legend_place.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::render::detail {

namespace {

font page_font(const page_text& t, const style& st) {
    font f = body_font(st);
    if (t.size_pt > 0) f.size_pt = t.size_pt;
    return f;
}

void draw_one(cairo_t* cr, const figure& fig, const page_text& t, const style& st) {
    if (!(t.alpha > 0)) return;
    // A fading text is drawn as a group so that its box and glyphs fade as one picture.
    const bool fading = t.alpha < 1;
    if (fading) cairo_push_group(cr);
    draw_text(cr, t.markup, page_font(t, st), t.c.value_or(st.foreground), t.x * fig.width_pt, t.y * fig.height_pt, t.anchor_x,
              t.anchor_y, 0.0, t.box);
    if (fading) {
        cairo_pop_group_to_source(cr);
        cairo_paint_with_alpha(cr, t.alpha);
    }
}

}  // namespace

// The page box a text covers: its logical box, widened for ink past it (italic overhang, sub-
// and superscripts) and for the padded background box.
rect page_text_bounds(cairo_t* cr, const figure& fig, const page_text& t, const style& st) {
    const font f = page_font(t, st);
    const text_box b = measure_text(cr, t.markup, f);
    const double x = t.x * fig.width_pt, y = t.y * fig.height_pt, pad = 0.5 * f.size_pt;
    return {x - t.anchor_x * b.width - pad, y - t.anchor_y * b.height - pad, b.width + 2 * pad, b.height + 2 * pad};
}

void mark_page(cairo_t* cr, tile_damage& damage, const rect& r) {
    if (!(r.w > 0 && r.h > 0)) return;
    double x0 = r.x, y0 = r.y, x1 = r.x + r.w, y1 = r.y + r.h;
    cairo_user_to_device(cr, &x0, &y0);
    cairo_user_to_device(cr, &x1, &y1);
    damage.mark({int(std::floor(std::min(x0, x1))) - 1, int(std::floor(std::min(y0, y1))) - 1, int(std::ceil(std::max(x0, x1))) + 1,
                 int(std::ceil(std::max(y0, y1))) + 1});
}

double draw_page_title(cairo_t* cr, const figure& fig, const rect& inner, const style& st) {
    if (fig.title.empty()) return 0;
    // A size step above the panels' titles, so that it reads as the figure's.
    font f = title_font(st);
    f.size_pt = fig.title_size_pt > 0 ? fig.title_size_pt : 1.25 * f.size_pt;
    const std::string markup = "<b>" + fig.title + "</b>";
    draw_text(cr, markup, f, st.foreground, inner.x + 0.5 * inner.w, inner.y, 0.5, 0.0);
    return measure_text(cr, markup, f).height + 0.6 * st.font_size_pt;
}

void draw_page_texts(cairo_t* cr, const figure& fig, bool moving, const style& st, tile_damage* damage) {
    for (const page_text& t : fig.texts) {
        if (t.moving != moving) continue;
        draw_one(cr, fig, t, st);
        if (damage && t.alpha > 0) mark_page(cr, *damage, page_text_bounds(cr, fig, t, st));
    }
}

void draw_cover_contents(cairo_t* cr, const figure& fig, const style& st) {
    set_color(cr, fig.cover->fill);
    cairo_paint(cr);
    for (page_text t : fig.cover->texts) {
        // A long title is made smaller to fit the frame's width, never cut at its edges.
        const font f = page_font(t, st);
        const double w = measure_text(cr, t.markup, f).width, room = 0.92 * fig.width_pt;
        if (w > room) t.size_pt = f.size_pt * room / w;
        draw_one(cr, fig, t, st);
    }
}

void draw_page_cover(cairo_t* cr, const figure& fig, const style& st, tile_damage* damage, cairo_surface_t* drawn) {
    if (!fig.cover || !(fig.cover->alpha > 0)) return;
    if (drawn) {
        cairo_set_source_surface(cr, drawn, 0, 0);
    } else {
        cairo_push_group(cr);
        draw_cover_contents(cr, fig, st);
        cairo_pop_group_to_source(cr);
    }
    cairo_paint_with_alpha(cr, fig.cover->alpha);
    if (damage) mark_page(cr, *damage, {0, 0, fig.width_pt, fig.height_pt});
}

}  // namespace kyvadlo::render::detail
