#include "render/legend_place.hpp"

#include "render/contour.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::render::detail {

namespace {

// A text of `markup` whose point (ax, ay) of its box lies at `at`.
rect text_at(cairo_t* cr, const std::string& markup, const font& f, point at, double ax, double ay) {
    const text_box b = measure_text(cr, markup, f);
    return {at.x - ax * b.width, at.y - ay * b.height, b.width, b.height};
}

void add_text_layer(cairo_t* cr, const transform& tr, const text_layer& t, const style& st, page_marks& m) {
    font f = body_font(st);
    if (t.size_pt > 0) f.size_pt = t.size_pt;
    m.texts.push_back(text_at(cr, t.markup, f, tr(t.at), t.anchor_x, t.anchor_y));
}

// The arrow's shaft and its text, placed as draw_arrow places them.
void add_arrow(cairo_t* cr, const transform& tr, const arrow_layer& a, const style& st, page_marks& m) {
    const point p0 = tr(a.from), p1 = tr(a.to);
    add_samples({p0, p1}, tr.plot, m.samples);
    const double len = std::hypot(p1.x - p0.x, p1.y - p0.y);
    if (a.markup.empty() || !(len > 0)) return;
    const double ux = (p1.x - p0.x) / len, uy = (p1.y - p0.y) / len;
    const double ax = a.anchor ? (*a.anchor)[0] : 0.5 + 0.5 * ux, ay = a.anchor ? (*a.anchor)[1] : 0.5 + 0.5 * uy;
    const double gap = a.anchor ? 0 : 0.2 * st.font_size_pt;
    m.texts.push_back(text_at(cr, a.markup, body_font(st), {p0.x - gap * ux, p0.y - gap * uy}, ax, ay));
}

// A reference line across the plot and its label, or a band's label, as draw_span places them.
void add_span(cairo_t* cr, const transform& tr, const span_layer& s, const style& st, page_marks& m) {
    const rect& pl = tr.plot;
    const double pad = 0.25 * st.font_size_pt;
    const font f = body_font(st);
    const double a = s.vertical ? tr.fx(s.lo) : tr.fy(s.lo), b = s.vertical ? tr.fx(s.hi) : tr.fy(s.hi);
    if (s.hi > s.lo) {
        const double lo = std::min(a, b);
        if (!s.markup.empty())
            m.texts.push_back(text_at(cr, s.markup, f, {s.vertical ? std::max(lo, pl.x) + pad : pl.x + pad, s.vertical ? pl.y + pad : std::max(lo, pl.y) + pad}, 0, 0));
        return;
    }
    if (s.vertical) add_samples({{a, pl.y}, {a, pl.y + pl.h}}, pl, m.samples);
    else add_samples({{pl.x, a}, {pl.x + pl.w, a}}, pl, m.samples);
    if (s.markup.empty()) return;
    if (s.vertical) m.texts.push_back(text_at(cr, s.markup, f, {a + pad, pl.y + pad}, 0, 0));
    else m.texts.push_back(text_at(cr, s.markup, f, {pl.x + pl.w - pad, a - pad}, 1, 1));
}

std::vector<point> on_page(const transform& tr, const polyline& pl) {
    std::vector<point> out;
    out.reserve(pl.size());
    for (const auto& q : pl) out.push_back(tr(q));
    return out;
}

}  // namespace

page_marks panel_marks(cairo_t* cr, const panel& p, const rect& plot, const style& st) {
    page_marks m;
    const transform tr{p.x, p.y, plot};
    for (const auto& item : p.layers) {
        const layer_content& layer = item.content;
        if (const auto* l = std::get_if<line_layer>(&layer)) {
            for (const auto& pl : l->lines) {
                if (l->line) {
                    add_samples(on_page(tr, pl), plot, m.samples);
                    continue;
                }
                for (const auto& q : on_page(tr, pl))  // markers alone: each one
                    if (std::isfinite(q.x) && std::isfinite(q.y)) add_samples({q}, plot, m.samples);
            }
        } else if (const auto* c = std::get_if<contour_layer>(&layer)) {
            for (double level : c->levels)
                for (const auto& pl : contour_lines(c->grid, level)) add_samples(on_page(tr, pl), plot, m.samples);
        } else if (const auto* t = std::get_if<text_layer>(&layer)) {
            add_text_layer(cr, tr, *t, st, m);
        } else if (const auto* a = std::get_if<arrow_layer>(&layer)) {
            add_arrow(cr, tr, *a, st, m);
        } else if (const auto* s = std::get_if<span_layer>(&layer)) {
            add_span(cr, tr, *s, st, m);
        }
    }
    return m;
}

legend_layout outside_legend_room(cairo_t* cr, const std::vector<legend_entry>& entries, rect& plot, const style& st) {
    const double inset = 0.6 * st.font_size_pt;
    const auto [w1, h1] = legend_size(cr, entries, st);
    int columns = 1;
    while (columns < int(entries.size()) && legend_size(cr, entries, st, columns + 1).first <= plot.w) ++columns;
    const auto [wc, hc] = legend_size(cr, entries, st, columns);
    const double beside = std::max(0.0, plot.w - w1 - inset) * plot.h, above = plot.w * std::max(0.0, plot.h - hc - inset);
    legend_layout out;
    if (columns > 1 && wc <= plot.w && above > beside) {
        out = {{0, 0, wc, hc}, columns, true};
        plot.y += hc + inset;
        plot.h -= hc + inset;
    } else {
        out = {{0, 0, w1, h1}, 1, false};
        plot.w -= w1 + inset;
    }
    return out;
}

legend_layout place_legend(cairo_t* cr, const panel& p, const rect& plot, const legend_layout& room, const style& st) {
    if (p.legend == panel::legend_pos::none) return {};
    const auto entries = legend_entries(p);
    if (entries.empty()) return {};
    if (p.legend != panel::legend_pos::outside_right) return {legend_box(cr, p, entries, plot, st)};
    const double inset = 0.6 * st.font_size_pt;
    legend_layout out = room;
    // Above: at the plot's right edge, so that it reads with the plot's top right.
    out.box.x = room.above ? plot.x + plot.w - room.box.w : plot.x + plot.w + inset;
    out.box.y = room.above ? plot.y - inset - room.box.h : plot.y;
    return out;
}

std::vector<rect> legend_candidates(const rect& plot, double w, double h, const style& st) {
    const double inset = 0.6 * st.font_size_pt;
    const double left = plot.x + inset, right = plot.x + plot.w - inset - w, mid_x = plot.x + 0.5 * (plot.w - w);
    const double top = plot.y + inset, bottom = plot.y + plot.h - inset - h, mid_y = plot.y + 0.5 * (plot.h - h);
    return {{right, top, w, h},   {left, top, w, h},   {left, bottom, w, h}, {right, bottom, w, h},
            {right, mid_y, w, h}, {left, mid_y, w, h}, {mid_x, bottom, w, h}, {mid_x, top, w, h}};
}

}  // namespace kyvadlo::render::detail
