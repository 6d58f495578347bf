// Stroke primitives of draw_figure: the data-to-page transform, strokes and dashes from the
// style, polylines, arrow heads and markers.
#include "core/interrupt.hpp"
#include "render/draw_parts.hpp"
#include "render/series_cycle.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::render {

namespace detail {

double transform::fx(double x) const {
    if (xa.scale == axis_scale::log)
        return plot.x + (std::log10(x) - std::log10(xa.min)) / (std::log10(xa.max) - std::log10(xa.min)) * plot.w;
    return plot.x + (x - xa.min) / (xa.max - xa.min) * plot.w;
}

double transform::fy(double y) const {
    if (ya.scale == axis_scale::log)
        return plot.y + plot.h - (std::log10(y) - std::log10(ya.min)) / (std::log10(ya.max) - std::log10(ya.min)) * plot.h;
    return plot.y + plot.h - (y - ya.min) / (ya.max - ya.min) * plot.h;
}

font body_font(const style& st) { return {st.font_family, st.font_size_pt}; }
font tick_font(const style& st) { return {st.font_family, st.tick_font_size_pt}; }
font title_font(const style& st) { return {st.font_family, st.title_font_size_pt}; }

void set_color(cairo_t* cr, const color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

color stroke_color(const stroke& s, const style& st) {
    if (s.c) return *s.c;
    return series_color(st, s.series);
}

void apply_stroke(cairo_t* cr, const stroke& s, const style& st) {
    set_color(cr, stroke_color(s, st));
    cairo_set_line_width(cr, s.width_pt.value_or(st.line_width_pt));
    const std::vector<double> dash = s.dash_pt ? *s.dash_pt : series_dash(st, s.series);
    cairo_set_dash(cr, dash.data(), int(dash.size()), 0);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, dash.empty() ? CAIRO_LINE_CAP_ROUND : CAIRO_LINE_CAP_BUTT);
}

void arrow_head(cairo_t* cr, point tip, double dx, double dy, double size) {
    const double n = std::hypot(dx, dy);
    if (!(n > 0)) return;
    dx /= n;
    dy /= n;
    const double back = size, half = 0.38 * size;
    cairo_save(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_move_to(cr, tip.x, tip.y);
    cairo_line_to(cr, tip.x - back * dx + half * dy, tip.y - back * dy - half * dx);
    cairo_line_to(cr, tip.x - 0.7 * back * dx, tip.y - 0.7 * back * dy);
    cairo_line_to(cr, tip.x - back * dx - half * dy, tip.y - back * dy + half * dx);
    cairo_close_path(cr);
    cairo_fill(cr);
    cairo_restore(cr);
}

namespace {

// Douglas-Peucker: keeps the points of pts[a..b] that deviate more than tol from the chord.
void simplify(const std::vector<point>& pts, std::size_t a, std::size_t b, double tol, std::vector<bool>& keep) {
    if (b <= a + 1) return;
    const double dx = pts[b].x - pts[a].x, dy = pts[b].y - pts[a].y, len = std::hypot(dx, dy);
    double worst = -1;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
        const double d = len > 0 ? std::fabs(dy * (pts[i].x - pts[a].x) - dx * (pts[i].y - pts[a].y)) / len
                                 : std::hypot(pts[i].x - pts[a].x, pts[i].y - pts[a].y);
        if (d > worst) {
            worst = d;
            at = i;
        }
    }
    if (worst <= tol) return;
    keep[at] = true;
    simplify(pts, a, at, tol, keep);
    simplify(pts, at, b, tol, keep);
}

void stroke_run(cairo_t* cr, const std::vector<point>& run) {
    if (run.size() < 2) return;
    // Points closer than 0.02 pt to the drawn line are dropped: invisible, and vector files
    // stay compact.
    std::vector<bool> keep(run.size(), false);
    keep.front() = keep.back() = true;
    simplify(run, 0, run.size() - 1, 0.02, keep);
    cairo_move_to(cr, run[0].x, run[0].y);
    for (std::size_t i = 1; i < run.size(); ++i)
        if (keep[i]) cairo_line_to(cr, run[i].x, run[i].y);
}

}  // namespace

void stroke_page_polyline(cairo_t* cr, const std::vector<point>& pts) {
    stroke_run(cr, pts);
    cairo_stroke(cr);
}

void stroke_polyline(cairo_t* cr, const transform& tr, const polyline& pl) {
    throw_if_interrupted();  // a figure of many curves takes seconds to draw
    std::vector<point> run;
    for (const auto& p : pl) {
        const point q = tr(p);
        if (!(std::isfinite(q.x) && std::isfinite(q.y))) {
            stroke_run(cr, run);
            run.clear();
            continue;
        }
        run.push_back(q);
    }
    stroke_run(cr, run);
    cairo_stroke(cr);
}

void arrows_along(cairo_t* cr, const std::vector<point>& pts, int n, double size) {
    if (n <= 0 || pts.size() < 2) return;
    std::vector<double> s(pts.size(), 0.0);
    for (std::size_t i = 1; i < pts.size(); ++i)
        s[i] = s[i - 1] + std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
    if (s.back() < 4 * size) return;  // too short to carry an arrow
    for (int k = 0; k < n; ++k) {
        const double target = s.back() * (k + 0.5) / n;
        const auto it = std::lower_bound(s.begin(), s.end(), target);
        const std::size_t i = std::clamp<std::size_t>(std::size_t(it - s.begin()), 1, pts.size() - 1);
        const double f = (target - s[i - 1]) / std::max(1e-12, s[i] - s[i - 1]);
        const point tip{pts[i - 1].x + f * (pts[i].x - pts[i - 1].x), pts[i - 1].y + f * (pts[i].y - pts[i - 1].y)};
        arrow_head(cr, tip, pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y, size);
    }
}

void marker_path(cairo_t* cr, marker_kind m, point c, double size) {
    const double r = 0.5 * size;
    switch (m) {
    case marker_kind::none: return;
    case marker_kind::circle:
        cairo_new_sub_path(cr);
        cairo_arc(cr, c.x, c.y, r, 0, 6.283185307179586);
        break;
    case marker_kind::square: cairo_rectangle(cr, c.x - r, c.y - r, size, size); break;
    case marker_kind::triangle:
        cairo_move_to(cr, c.x, c.y - 1.15 * r);
        cairo_line_to(cr, c.x + r, c.y + 0.6 * r);
        cairo_line_to(cr, c.x - r, c.y + 0.6 * r);
        cairo_close_path(cr);
        break;
    case marker_kind::diamond:
        cairo_move_to(cr, c.x, c.y - 1.2 * r);
        cairo_line_to(cr, c.x + r, c.y);
        cairo_line_to(cr, c.x, c.y + 1.2 * r);
        cairo_line_to(cr, c.x - r, c.y);
        cairo_close_path(cr);
        break;
    }
}

}  // namespace detail

color series_color(const style& st, int series) {
    return st.palette.empty() ? st.foreground : st.palette[series_slot_of(st.palette.size(), st.dashes.size(), series).color];
}

std::vector<double> series_dash(const style& st, int series) {
    return st.dashes.empty() ? std::vector<double>{} : st.dashes[series_slot_of(st.palette.size(), st.dashes.size(), series).dash];
}

}  // namespace kyvadlo::render
