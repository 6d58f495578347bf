#include "core/interrupt.hpp"
#include "render/contour.hpp"
#include "render/draw.hpp"
#include "render/draw_parts.hpp"
#include "render/legend_place.hpp"
#include "render/raster_lines.hpp"
#include "render/raster_squares.hpp"
#include "render/ticks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kyvadlo::render {


namespace {

using namespace detail;

std::vector<point> to_page(const transform& tr, const polyline& pl) {
    std::vector<point> out;
    out.reserve(pl.size());
    for (const auto& p : pl) out.push_back(tr(p));
    return out;
}


// How far a line layer's marks reach past its points: round joins and caps half the width,
// markers (the diamond the farthest) 0.6 of their size, arrow heads their size.
double mark_reach(const line_layer& l, const style& st) {
    double reach = l.line ? 0.5 * l.s.width_pt.value_or(st.line_width_pt) : 0;
    if (l.marker != marker_kind::none) reach = std::max(reach, 0.6 * l.marker_size_pt);
    if (l.arrows_per_line > 0) reach = std::max(reach, st.arrow_size_pt);
    return reach;
}

rect layer_bounds(cairo_t* cr, const transform& tr, const layer_content& item, const style& st);

rect intersect(const rect& r, const rect& s) {
    const double x0 = std::max(r.x, s.x), y0 = std::max(r.y, s.y);
    const double x1 = std::min(r.x + r.w, s.x + s.w), y1 = std::min(r.y + r.h, s.y + s.h);
    return {x0, y0, std::max(0.0, x1 - x0), std::max(0.0, y1 - y0)};
}

// Cairo's clip as a rectangle of user space (the whole surface where none is set).
rect clip_of(cairo_t* cr) {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    cairo_clip_extents(cr, &x0, &y0, &x1, &y1);
    return {x0, y0, x1 - x0, y1 - y0};
}

// With `damage`, each marker's pixels are marked in it (clipped to the plot). With `direct` (a
// moving layer's clip), circles on an image surface go straight into its pixels, as discs: a line
// of one point, as wide as the marker.
void draw_markers(cairo_t* cr, const transform& tr, const line_layer& l, const style& st, tile_damage* damage, const rect* direct) {
    if (l.marker == marker_kind::none) return;
    std::vector<point> centres;
    for (const auto& pl : l.lines)
        for (std::size_t i = std::size_t(std::max(0, l.marker_first)); i < pl.size(); i += std::size_t(std::max(1, l.marker_every)))
            centres.push_back(tr(pl[i]));
    // Squares on an image surface straight into its pixels (clipped to the plot, as
    // draw_layers clips); everything else, vector output included, as a path.
    if (l.marker == marker_kind::square && raster_squares(cr, centres, l.marker_size_pt, stroke_color(l.s, st), tr.plot, damage)) return;
    if (direct && l.marker == marker_kind::circle) {
        std::vector<std::vector<point>> discs;
        for (const point& q : centres)
            if (std::isfinite(q.x) && std::isfinite(q.y)) discs.push_back({q});
        if (raster_lines(cr, discs, l.marker_size_pt, stroke_color(l.s, st), *direct, damage)) return;
    }
    set_color(cr, stroke_color(l.s, st));
    const double reach = mark_reach(l, st);
    for (const point& q : centres)
        if (std::isfinite(q.x) && std::isfinite(q.y)) {
            marker_path(cr, l.marker, q, l.marker_size_pt);
            if (damage) mark_page(cr, *damage, intersect({q.x - reach, q.y - reach, 2 * reach, 2 * reach}, tr.plot));
        }
    cairo_fill(cr);
}

// A layer's lines on an image surface straight into its pixels, each polyline (its runs between
// non-finite points) one stroke, clipped to `clip` (what Cairo's clip of the panel holds);
// false where that does not apply (a vector surface).
bool raster_layer_lines(cairo_t* cr, const transform& tr, const line_layer& l, const style& st, const rect& clip, tile_damage* damage) {
    const std::vector<double> dash = l.s.dash_pt ? *l.s.dash_pt : series_dash(st, l.s.series);
    const double width = l.s.width_pt.value_or(st.line_width_pt);
    const rect within{clip.x - width - 1, clip.y - width - 1, clip.w + 2 * width + 2, clip.h + 2 * width + 2};
    const color c = stroke_color(l.s, st);
    std::vector<std::vector<point>> runs;
    for (const auto& pl : l.lines) {
        runs.assign(1, {});
        for (const auto& p : pl) {
            const point q = tr(p);
            if (std::isfinite(q.x) && std::isfinite(q.y)) runs.back().push_back(q);
            else if (!runs.back().empty()) runs.emplace_back();
        }
        // A stroke draws nothing for a run of one point.
        runs.erase(std::remove_if(runs.begin(), runs.end(), [](const auto& r) { return r.size() < 2; }), runs.end());
        if (!dash.empty()) {
            // Dashes as apply_stroke sets them: restarted at each run, their ends butt.
            std::vector<std::vector<point>> pieces;
            for (const auto& run : runs)
                for (auto& piece : dash_pieces(run, dash, within)) pieces.push_back(std::move(piece));
            if (!raster_lines(cr, pieces, width, c, clip, damage, line_end::butt)) return false;
            continue;
        }
        if (!raster_lines(cr, runs, width, c, clip, damage)) return false;
    }
    return true;
}

// With `direct` (a moving layer's clip: a video frame's), lines, solid or dashed, go straight
// into an image surface's pixels, marking what they change in `damage`; lines Cairo strokes mark
// the layer's box.
void draw_layer(cairo_t* cr, const transform& tr, const line_layer& l, const style& st, tile_damage* damage = nullptr,
                const rect* direct = nullptr) {
    apply_stroke(cr, l.s, st);
    if (l.line && !(direct && raster_layer_lines(cr, tr, l, st, *direct, damage))) {
        for (const auto& pl : l.lines) stroke_polyline(cr, tr, pl);
        if (damage) {
            line_layer lines_alone = l;
            lines_alone.marker = marker_kind::none;
            mark_page(cr, *damage, intersect(layer_bounds(cr, tr, lines_alone, st), tr.plot));
        }
    }
    draw_markers(cr, tr, l, st, damage, direct);
    if (l.arrows_per_line > 0) {
        set_color(cr, stroke_color(l.s, st));
        for (const auto& pl : l.lines) arrows_along(cr, to_page(tr, pl), l.arrows_per_line, st.arrow_size_pt);
    }
}

void draw_layer(cairo_t* cr, const transform& tr, const contour_layer& c, const style& st) {
    apply_stroke(cr, c.s, st);
    std::vector<std::vector<polyline>> traced_here;
    const auto& per_level = c.lines.size() == c.levels.size() ? c.lines : (traced_here = trace_levels(c.grid, c.levels));
    for (const auto& level : per_level)
        for (const auto& pl : level) stroke_polyline(cr, tr, pl);
    if (c.inline_labels) {
        // The level's value at the middle of each curve long enough to carry it, on a
        // background-coloured box that cuts the curve.
        for (std::size_t k = 0; k < c.levels.size(); ++k)
            for (const auto& pl : per_level[k]) {
                const double lv = c.levels[k];
                const auto page = to_page(tr, pl);
                double len = 0;
                for (std::size_t i = 1; i < page.size(); ++i) len += std::hypot(page[i].x - page[i - 1].x, page[i].y - page[i - 1].y);
                if (len < 6 * st.tick_font_size_pt) continue;
                const point m = page[page.size() / 3];
                const std::string label = figure_number(fmt::format("{:g}", lv), decimal_of(st));
                draw_text(cr, label, tick_font(st), st.foreground, m.x, m.y, 0.5, 0.5, 0.0, st.background);
            }
        apply_stroke(cr, c.s, st);
    }
    if (!c.direction || c.arrows_per_curve <= 0) return;
    set_color(cr, stroke_color(c.s, st));
    for (const auto& level : per_level)
        for (const auto& pl : level) {
            // Orient each curve along the motion: compare its tangent with the field at its middle.
            if (pl.size() < 3) continue;
            const std::size_t m = pl.size() / 2;
            const point d = c.direction->at(pl[m]);
            const double dot = d.x * (pl[m + 1].x - pl[m - 1].x) + d.y * (pl[m + 1].y - pl[m - 1].y);
            std::vector<point> page = to_page(tr, pl);
            if (dot < 0) std::reverse(page.begin(), page.end());
            arrows_along(cr, page, c.arrows_per_curve, st.arrow_size_pt);
        }
}

void draw_layer(cairo_t* cr, const transform& tr, const quiver_layer& q, const style& st) {
    apply_stroke(cr, q.s, st);
    cairo_set_dash(cr, nullptr, 0, 0);
    double longest = 0;
    for (const auto& v : q.vec) longest = std::max(longest, std::hypot(v.x * tr.plot.w / (tr.xa.max - tr.xa.min), v.y * tr.plot.h / (tr.ya.max - tr.ya.min)));
    if (!(longest > 0)) return;
    const double cell = 0.9 * std::sqrt(tr.plot.w * tr.plot.h / double(std::max<std::size_t>(1, q.at.size())));
    const double k = cell / longest;
    for (std::size_t i = 0; i < q.at.size(); ++i) {
        const point a = tr(q.at[i]);
        const double dx = q.vec[i].x * tr.plot.w / (tr.xa.max - tr.xa.min) * k;
        const double dy = -q.vec[i].y * tr.plot.h / (tr.ya.max - tr.ya.min) * k;
        cairo_move_to(cr, a.x, a.y);
        cairo_line_to(cr, a.x + dx, a.y + dy);
        cairo_stroke(cr);
        arrow_head(cr, {a.x + dx, a.y + dy}, dx, dy, std::min(st.arrow_size_pt, 0.5 * std::hypot(dx, dy)));
    }
}

void draw_layer(cairo_t* cr, const transform& tr, const heatmap_layer& h, const style& st) { draw_heatmap(cr, tr, h, st); }
void draw_layer(cairo_t* cr, const transform& tr, const streamline_layer& s, const style& st) { draw_streamlines(cr, tr, s, st); }

void draw_layer(cairo_t* cr, const transform& tr, const fill_layer& f, const style&) {
    bool first = true;
    for (const auto& p : f.outline) {
        const point q = tr(p);
        if (first) cairo_move_to(cr, q.x, q.y);
        else cairo_line_to(cr, q.x, q.y);
        first = false;
    }
    cairo_close_path(cr);
    set_color(cr, f.fill);
    cairo_fill(cr);
}

void draw_layer(cairo_t* cr, const transform& tr, const arrow_layer& a, const style& st) { draw_arrow(cr, tr, a, st); }
void draw_layer(cairo_t* cr, const transform& tr, const span_layer& s, const style& st) { draw_span(cr, tr, s, st); }

void draw_layer(cairo_t* cr, const transform& tr, const text_layer& t, const style& st) {
    font f = body_font(st);
    if (t.size_pt > 0) f.size_pt = t.size_pt;
    const point q = tr(t.at);
    draw_text(cr, t.markup, f, t.c.value_or(st.foreground), q.x, q.y, t.anchor_x, t.anchor_y, 0.0,
              t.boxed ? st.background : color{0, 0, 0, 0});
}

bool has_moving_layers(const panel& p) {
    return std::any_of(p.layers.begin(), p.layers.end(), [](const layer& l) { return l.moving; });
}

// A line layer that marks each mark's damage itself as it draws: markers alone, or lines
// with or without markers (no arrows).
bool marks_own_damage(const layer_content& item) {
    const auto* l = std::get_if<line_layer>(&item);
    return l && l->arrows_per_line == 0 && (l->line || l->marker != marker_kind::none);
}

// The smallest rectangle holding `r` and `s` (an empty `r`, w = 0, holds nothing).
rect hull(const rect& r, const rect& s) {
    if (r.w <= 0 || r.h <= 0) return s;
    const double x0 = std::min(r.x, s.x), y0 = std::min(r.y, s.y);
    return {x0, y0, std::max(r.x + r.w, s.x + s.w) - x0, std::max(r.y + r.h, s.y + s.h) - y0};
}

// A rectangle holding every mark one moving layer makes (before the plot's clip).
rect layer_bounds(cairo_t* cr, const transform& tr, const layer_content& item, const style& st) {
    if (const auto* l = std::get_if<line_layer>(&item)) {
        const double reach = mark_reach(*l, st);
        rect r;
        for (const auto& pl : l->lines)
            for (const auto& p : pl) {
                const point q = tr(p);
                if (std::isfinite(q.x) && std::isfinite(q.y)) r = hull(r, {q.x - reach, q.y - reach, 2 * reach, 2 * reach});
            }
        return r;
    }
    if (const auto* t = std::get_if<text_layer>(&item)) {
        // The logical box, widened for ink past it (italic overhang, sub- and superscripts)
        // and for the padded background box.
        font f = body_font(st);
        if (t->size_pt > 0) f.size_pt = t->size_pt;
        const text_box b = measure_text(cr, t->markup, f);
        const point q = tr(t->at);
        const double pad = 0.5 * f.size_pt;
        return {q.x - t->anchor_x * b.width - pad, q.y - t->anchor_y * b.height - pad, b.width + 2 * pad, b.height + 2 * pad};
    }
    return tr.plot;  // anything else: the whole plot
}

// The one visitor of a panel's contents: data layers in the plot's coordinates (tr), a
// surface or a rig across the panel's area (tr.plot as well: the area below a diagram's title).
void draw_content(cairo_t* cr, const transform& tr, const layer_content& item, const style& st) {
    std::visit([&](const auto& l) {
        using T = std::decay_t<decltype(l)>;
        if constexpr (std::is_same_v<T, surface_layer>) draw_surface3d(cr, l, tr.plot, st);
        else if constexpr (std::is_same_v<T, rig_layer>) draw_rig(cr, l, tr.plot, st);
        else draw_layer(cr, tr, l, st);
    }, item);
}

// A panel's still or moving layers, in its order; a panel with axes clips them to its plot.
// With `damage`, what each draws is marked in it.
void draw_layers(cairo_t* cr, const panel& p, const transform& tr, bool moving, const style& st,
                 tile_damage* damage = nullptr) {
    // A plot squeezed to nothing (text larger than its panel) shows nothing: Cairo would take
    // a negative height as a positive one.
    const bool any = std::any_of(p.layers.begin(), p.layers.end(), [&](const layer& l) { return l.moving == moving; });
    if (!any || !(tr.plot.w > 0 && tr.plot.h > 0)) return;
    cairo_save(cr);
    if (p.axes_shown) {
        cairo_rectangle(cr, tr.plot.x, tr.plot.y, tr.plot.w, tr.plot.h);
        cairo_clip(cr);
    }
    for (const layer& l : p.layers) {
        if (l.moving != moving) continue;
        throw_if_interrupted();
        // Moving lines and markers the same way whether a frame is drawn whole or over its
        // cached background, so that both give the same bytes; clipped as the panel is.
        if (moving && marks_own_damage(l.content)) {
            const rect clip = p.axes_shown ? tr.plot : clip_of(cr);
            draw_layer(cr, tr, std::get<line_layer>(l.content), st, damage, &clip);
            continue;
        }
        draw_content(cr, tr, l.content, st);
        if (damage) mark_page(cr, *damage, intersect(layer_bounds(cr, tr, l.content, st), tr.plot));
    }
    cairo_restore(cr);
}

// Where a panel with axes puts its plot, its ticks and their labels' room.
struct axes_layout {
    rect plot;
    std::vector<tick> xt, yt;
    double gap = 0, xtick_h = 0;
    const heatmap_layer* heat = nullptr;
    legend_layout legend;
};

axes_layout lay_out_axes(cairo_t* cr, const panel& p, const rect& outer, const style& st) {
    // About one labelled tick per 5 tick-font sizes of width (4 of height): narrow panels get
    // fewer ticks instead of overlapping labels.
    const int x_target = std::clamp(int(outer.w / (5.0 * st.tick_font_size_pt)), 2, 8);
    const int y_target = std::clamp(int(outer.h / (4.0 * st.tick_font_size_pt)), 2, 8);
    const auto xt = p.frame ? make_ticks(p.x, x_target, decimal_of(st), st.tick_decimals) : std::vector<tick>{};
    const auto yt = p.frame ? make_ticks(p.y, y_target, decimal_of(st), st.tick_decimals) : std::vector<tick>{};
    const font tf = tick_font(st), bf = body_font(st);
    double ytick_w = 0, xtick_h = 0;
    for (const auto& t : yt)
        if (!t.label.empty()) ytick_w = std::max(ytick_w, measure_text(cr, t.label, tf).width);
    for (const auto& t : xt)
        if (!t.label.empty()) xtick_h = std::max(xtick_h, measure_text(cr, t.label, tf).height);
    const double gap = 0.35 * st.tick_font_size_pt;
    const double xlabel_h = p.x.label.empty() || !p.frame ? 0 : measure_text(cr, p.x.label, bf).height + gap;
    const double ylabel_h = p.y.label.empty() || !p.frame ? 0 : measure_text(cr, p.y.label, bf).height + gap;
    // A panel letter shares the title's line, at the left.
    const double title_h = p.title.empty() && p.letter.empty()
                               ? 0
                               : measure_text(cr, p.title.empty() ? p.letter : p.title, title_font(st)).height + gap;
    // Half a tick label's width of room on the right, so the last x label is not clipped.
    const double right_pad = xt.empty() ? 2 : 0.5 * measure_text(cr, xt.back().label, tf).width + 2;
    rect plot{outer.x + ylabel_h + ytick_w + gap, outer.y + title_h + 0.5 * st.tick_font_size_pt,
              0, 0};
    plot.w = outer.x + outer.w - right_pad - plot.x;
    const heatmap_layer* heat = nullptr;
    for (const auto& l : p.layers)
        if (const auto* h = std::get_if<heatmap_layer>(&l.content)) heat = h;
    if (heat) plot.w -= colorbar_width(cr, *heat, st);
    plot.h = outer.y + outer.h - xlabel_h - xtick_h - gap - plot.y;
    legend_layout room;
    if (p.legend == panel::legend_pos::outside_right)
        if (const auto entries = legend_entries(p); !entries.empty()) room = outside_legend_room(cr, entries, plot, st);
    if (p.equal_aspect) {
        const double sx = plot.w / (p.x.max - p.x.min), sy = plot.h / (p.y.max - p.y.min);
        const double s = std::min(sx, sy);
        const double w = s * (p.x.max - p.x.min), h = s * (p.y.max - p.y.min);
        plot.x += 0.5 * (plot.w - w);
        plot.y += 0.5 * (plot.h - h);
        plot.w = w;
        plot.h = h;
    }
    return {plot, xt, yt, gap, xtick_h, heat, place_legend(cr, p, plot, room, st)};
}

// Everything of a panel with axes but its moving layers; returns the plot area.
axes_layout draw_axes_panel(cairo_t* cr, const panel& p, const rect& outer, const style& st) {
    const axes_layout layout = lay_out_axes(cr, p, outer, st);
    const auto& [plot, xt, yt, gap, xtick_h, heat, legend] = layout;
    const font tf = tick_font(st), bf = body_font(st);
    const transform tr{p.x, p.y, plot};

    // Grid at the major ticks.
    if (st.grid && p.frame) {
        set_color(cr, st.grid_color);
        cairo_set_line_width(cr, st.grid_width_pt);
        cairo_set_dash(cr, nullptr, 0, 0);
        for (const auto& t : xt)
            if (t.major) {
                cairo_move_to(cr, tr.fx(t.value), plot.y);
                cairo_line_to(cr, tr.fx(t.value), plot.y + plot.h);
            }
        for (const auto& t : yt)
            if (t.major) {
                cairo_move_to(cr, plot.x, tr.fy(t.value));
                cairo_line_to(cr, plot.x + plot.w, tr.fy(t.value));
            }
        cairo_stroke(cr);
    }
    // The still layers, clipped to the plot area.
    draw_layers(cr, p, tr, false, st);
    // Frame, inward ticks, labels.
    set_color(cr, st.foreground);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_width(cr, st.axis_width_pt);
    if (p.frame) {
        cairo_rectangle(cr, plot.x, plot.y, plot.w, plot.h);
        cairo_stroke(cr);
    }
    for (const auto& t : xt) {
        const double x = tr.fx(t.value), len = t.major ? st.tick_length_pt : 0.55 * st.tick_length_pt;
        cairo_move_to(cr, x, plot.y + plot.h);
        cairo_line_to(cr, x, plot.y + plot.h - len);
        cairo_move_to(cr, x, plot.y);
        cairo_line_to(cr, x, plot.y + len);
    }
    for (const auto& t : yt) {
        const double y = tr.fy(t.value), len = t.major ? st.tick_length_pt : 0.55 * st.tick_length_pt;
        cairo_move_to(cr, plot.x, y);
        cairo_line_to(cr, plot.x + len, y);
        cairo_move_to(cr, plot.x + plot.w, y);
        cairo_line_to(cr, plot.x + plot.w - len, y);
    }
    cairo_stroke(cr);
    for (const auto& t : xt)
        if (!t.label.empty())
            draw_text(cr, t.label, tf, st.foreground, tr.fx(t.value), plot.y + plot.h + gap, 0.5, 0.0);
    for (const auto& t : yt)
        if (!t.label.empty())
            draw_text(cr, t.label, tf, st.foreground, plot.x - gap, tr.fy(t.value), 1.0, 0.5);
    if (!p.x.label.empty() && p.frame)
        draw_text(cr, p.x.label, bf, st.foreground, plot.x + 0.5 * plot.w,
                  plot.y + plot.h + gap + xtick_h + gap, 0.5, 0.0);
    if (!p.y.label.empty() && p.frame)
        draw_text(cr, p.y.label, bf, st.foreground, outer.x, plot.y + 0.5 * plot.h, 0.5, 0.0,
                  1.5707963267948966);
    if (!p.title.empty())
        draw_text(cr, p.title, title_font(st), st.foreground, plot.x + 0.5 * plot.w, outer.y, 0.5, 0.0);
    if (!p.letter.empty()) draw_text(cr, p.letter, title_font(st), st.foreground, outer.x, outer.y, 0.0, 0.0);
    if (heat) draw_colorbar(cr, plot, *heat, st);
    if (!has_moving_layers(p)) draw_legend(cr, p, legend, st);
    return layout;
}

// A panel's share of the page: its position within the margins, less half a gap to each
// neighbour.
// The page inside its margins, below the figure's title, which is drawn (none: the whole page).
rect page_inner(cairo_t* cr, const figure& fig, const style& st) {
    const double m = st.margin_pt;
    rect inner{m, m, fig.width_pt - 2 * m, fig.height_pt - 2 * m};
    const double title_h = draw_page_title(cr, fig, inner, st);
    inner.y += title_h;
    inner.h -= title_h;
    return inner;
}

rect outer_rect(const rect& inner, const panel& p, const style& st) {
    const double gx = p.left > 0 ? 0.5 * st.panel_gap_pt : 0, gy = p.top > 0 ? 0.5 * st.panel_gap_pt : 0;
    const double gx2 = p.left + p.width < 0.999 ? 0.5 * st.panel_gap_pt : 0;
    const double gy2 = p.top + p.height < 0.999 ? 0.5 * st.panel_gap_pt : 0;
    return {inner.x + p.left * inner.w + gx, inner.y + p.top * inner.h + gy, p.width * inner.w - gx - gx2,
            p.height * inner.h - gy - gy2};
}

// A panel without axes (a diagram): its letter and title at the top, drawn when `draw`; returns
// the area below them, which its contents fill.
rect diagram_area(cairo_t* cr, const panel& p, const rect& outer, const style& st, bool draw) {
    rect area = outer;
    if (draw && !p.letter.empty()) draw_text(cr, p.letter, title_font(st), st.foreground, outer.x, outer.y, 0.0, 0.0);
    if (!p.title.empty() || !p.letter.empty()) {
        if (draw && !p.title.empty()) draw_text(cr, p.title, title_font(st), st.foreground, outer.x + 0.5 * outer.w, outer.y, 0.5, 0.0);
        const double th = measure_text(cr, p.title.empty() ? p.letter : p.title, title_font(st)).height + 0.5 * st.font_size_pt;
        area.y += th;
        area.h -= th;
    }
    return area;
}

}  // namespace

figure_layout lay_out_figure(const figure& fig, const style& st) {
    // Text is measured without hinting, so any surface measures it as the page will have it.
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(s);
    figure_layout layout;
    const rect inner = page_inner(cr, fig, st);  // the title drawn on the scratch surface, measured
    for (const auto& p : fig.panels) {
        const rect outer = outer_rect(inner, p, st);
        const axes_layout a = p.axes_shown ? lay_out_axes(cr, p, outer, st) : axes_layout{};
        layout.plots.push_back(p.axes_shown ? a.plot : diagram_area(cr, p, outer, st, false));
        layout.legends.push_back(a.legend);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    return layout;
}

figure_layout draw_fixed(cairo_t* cr, const figure& fig, const style& st) {
    figure_layout layout;
    set_color(cr, st.background);
    cairo_paint(cr);
    const rect inner = page_inner(cr, fig, st);
    for (const auto& p : fig.panels) {
        const rect outer = outer_rect(inner, p, st);
        if (p.axes_shown) {
            const axes_layout a = draw_axes_panel(cr, p, outer, st);
            layout.plots.push_back(a.plot);
            layout.legends.push_back(a.legend);
            continue;
        }
        const rect area = diagram_area(cr, p, outer, st, true);
        layout.plots.push_back(area);
        layout.legends.push_back({});
        draw_layers(cr, p, transform{p.x, p.y, area}, false, st);
    }
    draw_page_texts(cr, fig, false, st);
    return layout;
}

void draw_moving(cairo_t* cr, const figure& fig, const style& st, const figure_layout& layout, tile_damage* damage, cairo_surface_t* cover) {
    if (layout.plots.size() != fig.panels.size() || layout.legends.size() != fig.panels.size()) throw std::logic_error("draw_moving: the layout is of another figure");
    for (std::size_t i = 0; i < fig.panels.size(); ++i) {
        const panel& p = fig.panels[i];
        if (!has_moving_layers(p)) continue;
        draw_layers(cr, p, transform{p.x, p.y, layout.plots[i]}, true, st, damage);
        if (!p.axes_shown) continue;
        draw_legend(cr, p, layout.legends[i], st);
        if (const rect& b = layout.legends[i].box; damage && b.w > 0) {
            const double w = st.axis_width_pt;  // its frame's stroke
            mark_page(cr, *damage, {b.x - w, b.y - w, b.w + 2 * w, b.h + 2 * w});
        }
    }
    draw_page_texts(cr, fig, true, st, damage);
    draw_page_cover(cr, fig, st, damage, cover);
}

void draw_figure(cairo_t* cr, const figure& fig, const style& st) {
    throw_if_interrupted();
    draw_moving(cr, fig, st, draw_fixed(cr, fig, st));
}

std::string figure_bytes(format f, const page& p, const figure& fig, const style& st) {
    return render_to_bytes(f, p, [&](cairo_t* cr) { draw_figure(cr, fig, st); });
}

}  // namespace kyvadlo::render
