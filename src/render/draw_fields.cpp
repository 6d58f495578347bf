// Heat maps with a colour bar, and streamlines of a vector field.
#include "core/interrupt.hpp"
#include "render/draw_parts.hpp"
#include "render/ticks.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::render::detail {

namespace {

// Abutting cells on a raster: antialiased edges let the background show through where two
// partly covered edges meet (faint stripes at 100-150 dpi), so each pixel goes to the cell over
// its centre instead. Vector files keep antialiasing to their viewer.
class cells_snapped {
public:
    explicit cells_snapped(cairo_t* cr) : cr_(cr), was_(cairo_get_antialias(cr)) {
        if (cairo_surface_get_type(cairo_get_target(cr)) == CAIRO_SURFACE_TYPE_IMAGE) cairo_set_antialias(cr, CAIRO_ANTIALIAS_NONE);
    }
    ~cells_snapped() { cairo_set_antialias(cr_, was_); }
    cells_snapped(const cells_snapped&) = delete;
    cells_snapped& operator=(const cells_snapped&) = delete;

private:
    cairo_t* cr_;
    cairo_antialias_t was_;
};

}  // namespace

void draw_heatmap(cairo_t* cr, const transform& tr, const heatmap_layer& h, const style& st) {
    // Cells as filled rectangles, so that vector files stay vector; runs of equal colour along
    // a row (after quantising to 96 levels, below what the eye separates in these maps) are
    // merged into one rectangle.
    const cells_snapped snapped(cr);
    const auto& g = h.grid;
    const double dx = (g.x1 - g.x0) / (g.nx - 1), dy = (g.y1 - g.y0) / (g.ny - 1);
    for (int j = 0; j < g.ny; ++j) {
        throw_if_interrupted();  // a fine map is many rectangles
        int i = 0;
        while (i < g.nx) {
            auto level = [&](int ii) {
                const double v = g.values[std::size_t(j) * g.nx + ii];
                return std::isfinite(v) ? int(std::lround(95 * std::clamp((v - h.v_min) / (h.v_max - h.v_min), 0.0, 1.0))) : -1;
            };
            const int q = level(i);
            int k = i + 1;
            while (k < g.nx && level(k) == q) ++k;
            if (q >= 0) {
                const double xa = tr.fx(g.x0 + (i - 0.5) * dx), xb = tr.fx(g.x0 + (k - 0.5) * dx);
                const double ya = tr.fy(g.y0 + (j - 0.5) * dy), yb = tr.fy(g.y0 + (j + 0.5) * dy);
                // A quarter point of overlap hides the seams between rectangles.
                cairo_rectangle(cr, std::min(xa, xb) - 0.12, std::min(ya, yb) - 0.12, std::fabs(xb - xa) + 0.24,
                                std::fabs(yb - ya) + 0.24);
                set_color(cr, sample(st.map, q / 95.0));
                cairo_fill(cr);
            }
            i = k;
        }
    }
}

double colorbar_width(cairo_t* cr, const heatmap_layer& h, const style& st) {
    axis a{h.v_min, h.v_max, axis_scale::linear, tick_kind::automatic, ""};
    double w = 0;
    for (const auto& t : make_ticks(a, 5, decimal_of(st), st.tick_decimals)) w = std::max(w, measure_text(cr, t.label, tick_font(st)).width);
    const double label_h = h.bar_label.empty() ? 0 : measure_text(cr, h.bar_label, body_font(st)).height;
    return 0.8 * st.font_size_pt + 1.2 * st.font_size_pt + 0.4 * st.font_size_pt + w + 0.5 * st.font_size_pt + label_h;
}

void draw_colorbar(cairo_t* cr, const rect& plot, const heatmap_layer& h, const style& st) {
    const double x = plot.x + plot.w + 0.8 * st.font_size_pt, w = 1.2 * st.font_size_pt;
    const int n = 128;
    {
        const cells_snapped snapped(cr);
        for (int k = 0; k < n; ++k) {
            const double y0 = plot.y + plot.h * (1.0 - double(k + 1) / n), y1 = plot.y + plot.h * (1.0 - double(k) / n);
            cairo_rectangle(cr, x, y0 - 0.1, w, y1 - y0 + 0.2);
            set_color(cr, sample(st.map, (k + 0.5) / n));
            cairo_fill(cr);
        }
    }
    set_color(cr, st.foreground);
    cairo_set_line_width(cr, st.axis_width_pt);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_rectangle(cr, x, plot.y, w, plot.h);
    cairo_stroke(cr);
    axis a{h.v_min, h.v_max, axis_scale::linear, tick_kind::automatic, ""};
    double label_w = 0;
    for (const auto& t : make_ticks(a, 5, decimal_of(st), st.tick_decimals)) {
        const double y = plot.y + plot.h * (1.0 - (t.value - h.v_min) / (h.v_max - h.v_min));
        cairo_move_to(cr, x + w, y);
        cairo_line_to(cr, x + w - 0.6 * st.tick_length_pt, y);
        cairo_stroke(cr);
        draw_text(cr, t.label, tick_font(st), st.foreground, x + w + 0.4 * st.font_size_pt, y, 0.0, 0.5);
        label_w = std::max(label_w, measure_text(cr, t.label, tick_font(st)).width);
    }
    if (!h.bar_label.empty())
        draw_text(cr, h.bar_label, body_font(st), st.foreground, x + w + 0.9 * st.font_size_pt + label_w,
                  plot.y + 0.5 * plot.h, 0.5, 0.0, 1.5707963267948966);
}

void draw_streamlines(cairo_t* cr, const transform& tr, const streamline_layer& s, const style& st) {
    // Traced in page coordinates (so that steps are even on the page) with midpoint steps of
    // 1 pt, each way from its seed, until it leaves the plot, stalls, or reaches 40% of the
    // plot's diagonal.
    apply_stroke(cr, s.s, st);
    const double sx = tr.plot.w / (tr.xa.max - tr.xa.min), sy = tr.plot.h / (tr.ya.max - tr.ya.min);
    auto dir = [&](point page) {
        const point data{tr.xa.min + (page.x - tr.plot.x) / sx, tr.ya.min + (tr.plot.y + tr.plot.h - page.y) / sy};
        const point f = s.field.at(data);
        const point d{f.x * sx, -f.y * sy};
        const double n = std::hypot(d.x, d.y);
        return n > 0 && std::isfinite(n) ? point{d.x / n, d.y / n} : point{0, 0};
    };
    auto inside = [&](point p) {
        return p.x >= tr.plot.x && p.x <= tr.plot.x + tr.plot.w && p.y >= tr.plot.y && p.y <= tr.plot.y + tr.plot.h;
    };
    const double max_len = 0.4 * std::hypot(tr.plot.w, tr.plot.h), h = 1.0;
    for (int j = 0; j < s.seeds_y; ++j)
        for (int i = 0; i < s.seeds_x; ++i) {
            throw_if_interrupted();
            const point seed{tr.plot.x + tr.plot.w * (i + 0.5) / s.seeds_x, tr.plot.y + tr.plot.h * (j + 0.5) / s.seeds_y};
            std::vector<point> back, fwd;
            for (double sign : {-1.0, 1.0}) {
                auto& out = sign < 0 ? back : fwd;
                point p = seed;
                for (double len = 0; len < 0.5 * max_len; len += h) {
                    const point d1 = dir(p);
                    const point mid{p.x + 0.5 * h * sign * d1.x, p.y + 0.5 * h * sign * d1.y};
                    const point d2 = dir(mid);
                    if (d2.x == 0 && d2.y == 0) break;
                    p = {p.x + h * sign * d2.x, p.y + h * sign * d2.y};
                    if (!inside(p)) break;
                    out.push_back(p);
                }
            }
            std::vector<point> line(back.rbegin(), back.rend());
            line.push_back(seed);
            line.insert(line.end(), fwd.begin(), fwd.end());
            if (line.size() < 4) continue;
            stroke_page_polyline(cr, line);
            set_color(cr, stroke_color(s.s, st));
            const std::size_t m = back.size();  // the seed: the arrow sits there
            if (m + 1 < line.size()) arrow_head(cr, line[m + 1], line[m + 1].x - line[m].x, line[m + 1].y - line[m].y, 0.8 * st.arrow_size_pt);
            apply_stroke(cr, s.s, st);
        }
}

}  // namespace kyvadlo::render::detail
