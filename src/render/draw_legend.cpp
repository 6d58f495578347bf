// Panel legends: the entries of a panel's layers, the box's size and place, and its drawing.
#include "render/draw_parts.hpp"

#include <algorithm>

namespace kyvadlo::render::detail {

std::vector<legend_entry> legend_entries(const panel& p) {
    std::vector<legend_entry> entries;
    for (const auto& l : p.layers) {
        if (const auto* ll = std::get_if<line_layer>(&l.content); ll && !ll->legend.empty())
            entries.push_back({ll->s, ll->legend, ll->marker, ll->marker_size_pt, ll->line});
        if (const auto* cl = std::get_if<contour_layer>(&l.content); cl && !cl->legend.empty()) entries.push_back({cl->s, cl->legend});
        if (const auto* sl = std::get_if<span_layer>(&l.content); sl && !sl->legend.empty()) entries.push_back({sl->s, sl->legend});
    }
    return entries;
}

// Width and height of the legend box, pt.
std::pair<double, double> legend_size(cairo_t* cr, const std::vector<legend_entry>& entries, const style& st) {
    const font f = body_font(st);
    const double sample_w = 2.4 * st.font_size_pt, gap = 0.5 * st.font_size_pt, pad = 0.5 * st.font_size_pt;
    double text_w = 0, row_h = 0;
    for (const auto& e : entries) {
        const auto b = measure_text(cr, e.label, f);
        text_w = std::max(text_w, b.width);
        row_h = std::max(row_h, b.height);
    }
    return {pad + sample_w + gap + text_w + pad, pad + row_h * double(entries.size()) + pad * 0.6};
}

// Where a panel's legend box lies on the page.
rect legend_box(cairo_t* cr, const panel& p, const std::vector<legend_entry>& entries, const rect& plot, const style& st) {
    const auto [box_w, box_h] = legend_size(cr, entries, st);
    const bool outside = p.legend == panel::legend_pos::outside_right;
    const bool right = p.legend == panel::legend_pos::top_right || p.legend == panel::legend_pos::bottom_right;
    const bool bottom = p.legend == panel::legend_pos::bottom_left || p.legend == panel::legend_pos::bottom_right;
    const double inset = 0.6 * st.font_size_pt;
    const double bx = outside ? plot.x + plot.w + inset : right ? plot.x + plot.w - inset - box_w : plot.x + inset;
    const double by = outside ? plot.y : bottom ? plot.y + plot.h - inset - box_h : plot.y + inset;
    return {bx, by, box_w, box_h};
}

void draw_legend(cairo_t* cr, const panel& p, const rect& plot, const style& st) {
    const auto entries = legend_entries(p);
    if (entries.empty() || p.legend == panel::legend_pos::none) return;
    const font f = body_font(st);
    const double sample_w = 2.4 * st.font_size_pt, gap = 0.5 * st.font_size_pt, pad = 0.5 * st.font_size_pt;
    const auto [bx, by, box_w, box_h] = legend_box(cr, p, entries, plot, st);
    const double row_h = (box_h - 1.6 * pad) / double(entries.size());
    cairo_rectangle(cr, bx, by, box_w, box_h);
    set_color(cr, st.background);
    cairo_fill_preserve(cr);
    set_color(cr, st.foreground);
    cairo_set_line_width(cr, 0.5 * st.axis_width_pt);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const double cy = by + pad + row_h * (double(i) + 0.5);
        apply_stroke(cr, entries[i].s, st);
        if (entries[i].line) {
            cairo_move_to(cr, bx + pad, cy);
            cairo_line_to(cr, bx + pad + sample_w, cy);
            cairo_stroke(cr);
        }
        if (entries[i].marker != marker_kind::none) {
            set_color(cr, stroke_color(entries[i].s, st));
            marker_path(cr, entries[i].marker, {bx + pad + 0.5 * sample_w, cy}, entries[i].marker_size_pt);
            cairo_fill(cr);
        }
        draw_text(cr, entries[i].label, f, st.foreground, bx + pad + sample_w + gap, cy, 0.0, 0.5);
    }
}

}  // namespace kyvadlo::render::detail
