// Panel legends: the entries of a panel's layers, the box's size and place, and its drawing.
#include "render/draw_parts.hpp"
#include "render/legend_place.hpp"

#include <algorithm>
#include <cmath>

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

namespace {
// The legend's measures, pt: a stroke sample, the gaps, the padding and a column's gap.
struct legend_metrics {
    double sample_w, gap, pad, column_gap;
    explicit legend_metrics(const style& st)
        : sample_w(2.4 * st.font_size_pt), gap(0.5 * st.font_size_pt), pad(0.5 * st.font_size_pt), column_gap(1.2 * st.font_size_pt) {}
};

// The widest and the tallest label.
std::pair<double, double> label_extent(cairo_t* cr, const std::vector<legend_entry>& entries, const style& st) {
    const font f = body_font(st);
    double text_w = 0, row_h = 0;
    for (const auto& e : entries) {
        const auto b = measure_text(cr, e.label, f);
        text_w = std::max(text_w, b.width);
        row_h = std::max(row_h, b.height);
    }
    return {text_w, row_h};
}
}  // namespace

std::pair<double, double> legend_size(cairo_t* cr, const std::vector<legend_entry>& entries, const style& st, int columns) {
    const legend_metrics m(st);
    const auto [text_w, row_h] = label_extent(cr, entries, st);
    const int c = std::max(1, columns);
    const double rows = std::ceil(double(entries.size()) / c);
    return {m.pad + c * (m.sample_w + m.gap + text_w) + (c - 1) * m.column_gap + m.pad, m.pad + row_h * rows + m.pad * 0.6};
}

// Where a panel's legend box lies on the page.
rect legend_box(cairo_t* cr, const panel& p, const std::vector<legend_entry>& entries, const rect& plot, const style& st) {
    const auto [box_w, box_h] = legend_size(cr, entries, st);
    if (p.legend == panel::legend_pos::best) {
        const auto candidates = legend_candidates(plot, box_w, box_h, st);
        return candidates[least_covered(candidates, panel_marks(cr, p, plot, st))];
    }
    const bool outside = p.legend == panel::legend_pos::outside_right;
    const bool right = p.legend == panel::legend_pos::top_right || p.legend == panel::legend_pos::bottom_right;
    const bool bottom = p.legend == panel::legend_pos::bottom_left || p.legend == panel::legend_pos::bottom_right;
    const double inset = 0.6 * st.font_size_pt;
    const double bx = outside ? plot.x + plot.w + inset : right ? plot.x + plot.w - inset - box_w : plot.x + inset;
    const double by = outside ? plot.y : bottom ? plot.y + plot.h - inset - box_h : plot.y + inset;
    return {bx, by, box_w, box_h};
}

void draw_legend(cairo_t* cr, const panel& p, const legend_layout& where, const style& st) {
    const auto entries = legend_entries(p);
    if (entries.empty() || p.legend == panel::legend_pos::none || !(where.box.w > 0)) return;
    const font f = body_font(st);
    const legend_metrics m(st);
    const auto [bx, by, box_w, box_h] = where.box;
    const int columns = std::max(1, where.columns);
    const double rows = std::ceil(double(entries.size()) / columns);
    const double row_h = (box_h - 1.6 * m.pad) / rows;
    const double column_w = (box_w - 2 * m.pad + m.column_gap) / columns;
    cairo_rectangle(cr, bx, by, box_w, box_h);
    set_color(cr, st.background);
    cairo_fill_preserve(cr);
    set_color(cr, st.foreground);
    cairo_set_line_width(cr, 0.5 * st.axis_width_pt);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        // Row by row, so that the entries read in order across a band above the plot.
        const double x = bx + m.pad + column_w * double(i % std::size_t(columns));
        const double cy = by + m.pad + row_h * (double(i / std::size_t(columns)) + 0.5);
        apply_stroke(cr, entries[i].s, st);
        if (entries[i].line) {
            cairo_move_to(cr, x, cy);
            cairo_line_to(cr, x + m.sample_w, cy);
            cairo_stroke(cr);
        }
        if (entries[i].marker != marker_kind::none) {
            set_color(cr, stroke_color(entries[i].s, st));
            marker_path(cr, entries[i].marker, {x + 0.5 * m.sample_w, cy}, entries[i].marker_size_pt);
            cairo_fill(cr);
        }
        draw_text(cr, entries[i].label, f, st.foreground, x + m.sample_w + m.gap, cy, 0.0, 0.5);
    }
}

}  // namespace kyvadlo::render::detail
