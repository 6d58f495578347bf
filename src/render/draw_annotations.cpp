// Annotations of a plot: arrows between data points, and reference lines and bands that span
// the axes (their extent comes from the plot, not from the data).
#include "render/draw_parts.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::render::detail {

void draw_arrow(cairo_t* cr, const transform& tr, const arrow_layer& a, const style& st) {
    const point p0 = tr(a.from), p1 = tr(a.to);
    const double dx = p1.x - p0.x, dy = p1.y - p0.y, len = std::hypot(dx, dy);
    if (!(len > 0)) return;
    const double ux = dx / len, uy = dy / len;
    const double head = std::min(st.arrow_size_pt, 0.5 * len);
    apply_stroke(cr, a.s, st);
    // The shaft stops inside the head, so that its end does not show past the tip.
    cairo_move_to(cr, p0.x, p0.y);
    cairo_line_to(cr, p1.x - 0.8 * head * ux, p1.y - 0.8 * head * uy);
    cairo_stroke(cr);
    set_color(cr, stroke_color(a.s, st));
    arrow_head(cr, p1, dx, dy, head);
    if (a.markup.empty()) return;
    // Unset anchor: the text's box touches the tail on the side away from the arrow.
    const double ax = a.anchor ? (*a.anchor)[0] : 0.5 + 0.5 * ux, ay = a.anchor ? (*a.anchor)[1] : 0.5 + 0.5 * uy;
    const double gap = a.anchor ? 0 : 0.2 * st.font_size_pt;
    draw_text(cr, a.markup, body_font(st), st.foreground, p0.x - gap * ux, p0.y - gap * uy, ax, ay);
}

void draw_span(cairo_t* cr, const transform& tr, const span_layer& s, const style& st) {
    const rect& pl = tr.plot;
    const double pad = 0.25 * st.font_size_pt;
    const font f = body_font(st);
    const double a = s.vertical ? tr.fx(s.lo) : tr.fy(s.lo), b = s.vertical ? tr.fx(s.hi) : tr.fy(s.hi);
    if (s.hi > s.lo) {
        const double lo = std::min(a, b), hi = std::max(a, b);
        if (s.vertical) cairo_rectangle(cr, lo, pl.y, hi - lo, pl.h);
        else cairo_rectangle(cr, pl.x, lo, pl.w, hi - lo);
        set_color(cr, s.fill);
        cairo_fill(cr);
        // The label at the band's top left, inside the plot where the band runs past it.
        if (!s.markup.empty())
            draw_text(cr, s.markup, f, st.foreground, s.vertical ? std::max(lo, pl.x) + pad : pl.x + pad,
                      s.vertical ? pl.y + pad : std::max(lo, pl.y) + pad, 0, 0);
        return;
    }
    apply_stroke(cr, s.s, st);
    if (s.vertical) {
        cairo_move_to(cr, a, pl.y);
        cairo_line_to(cr, a, pl.y + pl.h);
    } else {
        cairo_move_to(cr, pl.x, a);
        cairo_line_to(cr, pl.x + pl.w, a);
    }
    cairo_stroke(cr);
    if (s.markup.empty()) return;
    if (s.vertical) draw_text(cr, s.markup, f, st.foreground, a + pad, pl.y + pad, 0, 0);
    else draw_text(cr, s.markup, f, st.foreground, pl.x + pl.w - pad, a - pad, 1, 1);
}

}  // namespace kyvadlo::render::detail
