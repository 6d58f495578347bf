#include "render/raster_lines.hpp"

#include "render/pixel_over.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace kyvadlo::render {

namespace {

// A segment from a to a + d in device pixels, with the pixel rows [j0, j1] its capsule can reach.
struct segment {
    double ax, ay, dx, dy;
    double inv_len2;     // 1 / |d|^2, 0 for a point
    double x_lo, x_hi;   // its box's columns, widened by the reach
    double slope = 0;    // -n_y / n_x of its normal n: how far its band's centre moves a row
    double half_row = 0; // the band's half width along a row, reach / |n_x|; 0: no band bound
    double nx = 0, ny = 1;  // its unit normal
    // The pixel's area cut by an edge of its direction (edge_cover), from its normal's larger
    // and smaller component in magnitude, a >= b: (a + b) / 2, (a - b) / 2, 1 / a, 1 / 2ab.
    double hi = 0.5, lo = 0.5, inv_a = 1, inv_2ab = 0;
    double len = 0;                             // |d|
    bool butt_start = false, butt_end = false;  // cut square across there: a run's end, butt
    int j0 = 0, j1 = -1;
};

// The fraction of a pixel on the near side of a straight edge of g's direction s from the
// pixel's centre (negative: the centre is outside): the area the edge cuts, exactly.
inline double edge_cover(double s, const segment& g) {
    if (s <= -g.hi) return 0;
    if (s >= g.hi) return 1;
    if (s < -g.lo) return (s + g.hi) * (s + g.hi) * g.inv_2ab;
    if (s > g.lo) return 1 - (g.hi - s) * (g.hi - s) * g.inv_2ab;
    return 0.5 + s * g.inv_a;
}

// The part [t0, t1] of the segment from a to a + d (t from 0 to 1) inside the box [x0, x1] x
// [y0, y1] (Liang and Barsky's clipping), or nothing (t0 > t1).
std::pair<double, double> inside_box(double ax, double ay, double dx, double dy, double x0, double y0, double x1, double y1) {
    double t0 = 0, t1 = 1;
    const auto edge = [&](double p, double q) {  // the part where p t <= q
        if (p == 0) {
            if (q < 0) t0 = 2, t1 = -1;
        } else if (const double r = q / p; p < 0) {
            t0 = std::max(t0, r);
        } else {
            t1 = std::min(t1, r);
        }
    };
    edge(-dx, ax - x0);
    edge(dx, x1 - ax);
    edge(-dy, ay - y0);
    edge(dy, y1 - ay);
    return {t0, t1};
}


}  // namespace

bool raster_lines(cairo_t* cr, const std::vector<std::vector<point>>& runs, double width, color c, const rect& clip,
                  tile_damage* damage, line_end ends) {
    cairo_matrix_t m;
    cairo_surface_t* s = direct_target(cr, m);
    // A line's width is the same both ways only on an unstretched page.
    if (!s || !(std::fabs(m.yy - m.xx) <= 1e-12 * m.xx)) return false;

    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const double cx0 = std::max(0.0, m.xx * clip.x + m.x0), cx1 = std::min(double(w), m.xx * (clip.x + clip.w) + m.x0);
    const double cy0 = std::max(0.0, m.yy * clip.y + m.y0), cy1 = std::min(double(h), m.yy * (clip.y + clip.h) + m.y0);
    if (!(cx1 > cx0 && cy1 > cy0) || !(width > 0)) return true;
    const int ci0 = int(std::floor(cx0)), ci1 = int(std::ceil(cx1)), cj0 = int(std::floor(cy0)), cj1 = int(std::ceil(cy1));

    // Past half the width and half a pixel's diagonal no pixel is touched.
    const double half = 0.5 * width * m.xx, reach = half + 0.7072;

    // Reused from call to call (a frame makes a thousand): the segments, those a row meets, the
    // columns each reaches in it, and the row's coverage, of which each row clears what it uses.
    thread_local std::vector<segment> segs;
    thread_local std::vector<const segment*> active;
    thread_local std::vector<std::pair<int, int>> spans;
    thread_local std::vector<float> cover;
    segs.clear();
    active.clear();
    const bool butt = ends == line_end::butt;
    // Segments reaching far off the page are cut at a box past it by more than the reach, where
    // their ends show nothing: a point far off is finite but huge, its square maybe past a
    // double's range.
    const double bx0 = -reach - 2, by0 = -reach - 2, bx1 = w + reach + 2, by1 = h + reach + 2;
    for (const auto& run : runs) {
        // A run's butt ends are those of its first and last segments of some length.
        std::size_t first = 0, last = run.size() > 0 ? run.size() - 1 : 0;
        while (first + 1 < run.size() && run[first].x == run[first + 1].x && run[first].y == run[first + 1].y) ++first;
        while (last > 0 && run[last].x == run[last - 1].x && run[last].y == run[last - 1].y) --last;
        for (std::size_t k = 0; k + 1 < run.size() || (k == 0 && run.size() == 1 && !butt); ++k) {
            const point p = run[k], q = run.size() == 1 ? run[k] : run[k + 1];
            double ax = m.xx * p.x + m.x0, ay = m.yy * p.y + m.y0, bx = m.xx * q.x + m.x0, by = m.yy * q.y + m.y0;
            if (!(std::isfinite(ax) && std::isfinite(ay) && std::isfinite(bx) && std::isfinite(by))) continue;
            if (std::max({ax, bx}) > bx1 || std::min({ax, bx}) < bx0 || std::max({ay, by}) > by1 || std::min({ay, by}) < by0) {
                const auto [t0, t1] = inside_box(ax, ay, bx - ax, by - ay, bx0, by0, bx1, by1);
                if (!(t0 <= t1)) continue;
                const double dx = bx - ax, dy = by - ay;
                bx = ax + t1 * dx, by = ay + t1 * dy, ax += t0 * dx, ay += t0 * dy;
            }
            segment g{ax, ay, bx - ax, by - ay, 0, std::min(ax, bx) - reach, std::max(ax, bx) + reach};
            const double len2 = g.dx * g.dx + g.dy * g.dy;
            if (butt && !(len2 > 0)) continue;  // a butt end draws nothing of no length
            g.butt_start = butt && k == first;
            g.butt_end = butt && k + 1 == last;
            if (len2 > 0) {
                g.inv_len2 = 1 / len2;
                const double len = std::sqrt(len2), nx = -g.dy / len, ny = g.dx / len;
                g.len = len;
                if (std::fabs(nx) > 1e-9) g.slope = -ny / nx, g.half_row = reach / std::fabs(nx);
                g.nx = nx, g.ny = ny;
                const double a = std::max(std::fabs(nx), std::fabs(ny)), b = std::min(std::fabs(nx), std::fabs(ny));
                g.hi = 0.5 * (a + b), g.lo = 0.5 * (a - b), g.inv_a = 1 / a, g.inv_2ab = b > 0 ? 1 / (2 * a * b) : 0;
            }
            // Rows whose centres (j + 1/2) lie within the reach of the segment's rows.
            const double y_lo = std::min(ay, by) - reach, y_hi = std::max(ay, by) + reach;
            // (Clamped before they become integers: a point far off the page is finite but huge.)
            g.j0 = std::max(cj0, int(std::ceil(std::clamp(y_lo - 0.5, -1.0, double(h)))));
            g.j1 = std::min(cj1 - 1, int(std::floor(std::clamp(y_hi - 0.5, -1.0, double(h)))));
            if (g.j0 <= g.j1 && g.x_hi > cx0 && g.x_lo < cx1) segs.push_back(g);
        }
    }
    if (segs.empty()) return true;
    std::sort(segs.begin(), segs.end(), [](const segment& a, const segment& b) { return a.j0 < b.j0; });

    const double alpha = 255.0 * std::clamp(c.a, 0.0, 1.0);
    const auto byte = [](double v) { return std::uint32_t(std::lround(255 * std::clamp(v, 0.0, 1.0))); };
    const lane_color src{(byte(c.r) << 16) | byte(c.b), (255u << 16) | byte(c.g)};

    cairo_surface_flush(s);
    std::uint8_t* data = cairo_image_surface_get_data(s);
    if (cover.size() < std::size_t(ci1 - ci0)) cover.resize(std::size_t(ci1 - ci0));
    int dx0 = w, dy0 = h, dx1 = 0, dy1 = 0;
    int band = -1, band_x0 = 0, band_x1 = 0;
    std::size_t next = 0;
    for (int j = segs.front().j0; j < cj1; ++j) {
        if (active.empty()) {
            if (next == segs.size()) break;
            j = std::max(j, segs[next].j0);
        }
        while (next < segs.size() && segs[next].j0 <= j) active.push_back(&segs[next++]);
        active.erase(std::remove_if(active.begin(), active.end(), [j](const segment* g) { return g->j1 < j; }), active.end());
        if (active.empty()) continue;
        const double yc = j + 0.5;
        // The columns each segment's capsule can reach in this row: its box, narrowed to the
        // band around its line where it has one.
        spans.clear();
        int u0 = ci1, u1 = ci0 - 1;
        for (const segment* g : active) {
            double lo = g->x_lo, hi = g->x_hi;
            if (g->half_row > 0) {
                const double centre = g->ax + g->slope * (yc - g->ay);
                lo = std::max(lo, centre - g->half_row);
                hi = std::min(hi, centre + g->half_row);
            }
            if (!(lo <= hi)) {  // none, or not a number for a segment far off the page
                spans.emplace_back(ci1, ci0 - 1);
                continue;
            }
            const int i0 = std::max(ci0, int(std::ceil(std::clamp(lo - 0.5, double(ci0) - 1, double(ci1)))));
            const int i1 = std::min(ci1 - 1, int(std::floor(std::clamp(hi - 0.5, double(ci0) - 1, double(ci1)))));
            spans.emplace_back(i0, i1);
            if (i0 <= i1) u0 = std::min(u0, i0), u1 = std::max(u1, i1);
        }
        if (u0 > u1) continue;
        float* cov = cover.data();  // column i at cov[i - ci0]
        std::fill(cov + (u0 - ci0), cov + (u1 - ci0) + 1, 0.0f);
        for (std::size_t a = 0; a < active.size(); ++a) {
            const segment& g = *active[a];
            // Along the row the position t along the segment and the signed distance from its
            // line change linearly; only past its ends does the distance take a square root.
            const double py = yc - g.ay, px0 = spans[a].first + 0.5 - g.ax;
            const double dt = g.dx * g.inv_len2, t0 = px0 * dt + py * g.dy * g.inv_len2;
            const double s0 = g.nx * px0 + g.ny * py;
            for (int i = spans[a].first, k = 0; i <= spans[a].second; ++i, ++k) {
                const double t = t0 + k * dt;
                // A butt end cuts the band across, a pixel's width soft (by the pixel's distance
                // along the segment from the end).
                // A dash under a pixel long is cut at both ends at once.
                bool along = t > 0 && t < 1;
                double cut = 1;
                if (g.butt_start && g.butt_end) {
                    along = true;
                    cut = std::clamp(std::min(1.0, 0.5 + t * g.len) + std::min(1.0, 0.5 + (1 - t) * g.len) - 1, 0.0, 1.0);
                } else if (g.butt_start && t <= 0.5) {
                    along = true, cut = std::clamp(0.5 + t * g.len, 0.0, 1.0);
                } else if (g.butt_end && t >= 0.5) {
                    along = true, cut = std::clamp(0.5 + (1 - t) * g.len, 0.0, 1.0);
                }
                double d;
                if (along) {
                    d = std::fabs(s0 + k * g.nx);
                } else {
                    const double ex = px0 + k - (t > 0 ? g.dx : 0), ey = py - (t > 0 ? g.dy : 0);
                    d = std::sqrt(ex * ex + ey * ey);
                }
                if (d >= reach || cut <= 0) continue;
                // The band of the segment's direction, at the pixel's distance from it: exact
                // along its length, close at its round ends.
                const double far_side = -half - d <= -g.hi ? 0.0 : edge_cover(-half - d, g);
                const float v = float(cut * (edge_cover(half - d, g) - far_side));
                cov[i - ci0] = std::max(cov[i - ci0], v);
            }
        }
        const double row_alpha = alpha * pixel_overlap(cy0, cy1, j);
        auto* row = reinterpret_cast<std::uint32_t*>(data + std::size_t(j) * std::size_t(stride));
        int r0 = w, r1 = -1;
        for (int i = u0; i <= u1; ++i) {
            if (cov[i - ci0] <= 0) continue;
            const double edge = (i == ci0 || i == ci1 - 1) ? pixel_overlap(cx0, cx1, i) : 1.0;
            const std::uint32_t a = std::uint32_t(row_alpha * double(cov[i - ci0]) * edge + 0.5);
            if (a == 0) continue;
            row[i] = over(row[i], src, a);
            r0 = std::min(r0, i);
            r1 = i;
        }
        if (r1 < r0) continue;
        // The damage a band of tile rows at a time: the columns its rows changed.
        if (damage && j / tile_damage::tile != band) {
            if (band_x1 > band_x0) damage->mark({band_x0, band * tile_damage::tile, band_x1, (band + 1) * tile_damage::tile});
            band = j / tile_damage::tile, band_x0 = r0, band_x1 = r1 + 1;
        }
        band_x0 = std::min(band_x0, r0), band_x1 = std::max(band_x1, r1 + 1);
        dx0 = std::min(dx0, r0), dx1 = std::max(dx1, r1 + 1), dy0 = std::min(dy0, j), dy1 = j + 1;
    }
    if (damage && band_x1 > band_x0) damage->mark({band_x0, band * tile_damage::tile, band_x1, (band + 1) * tile_damage::tile});
    if (dx1 > dx0 && dy1 > dy0) cairo_surface_mark_dirty_rectangle(s, dx0, dy0, dx1 - dx0, dy1 - dy0);
    return true;
}

std::vector<std::vector<point>> dash_pieces(const std::vector<point>& run, const std::vector<double>& dash, const rect& within) {
    std::vector<std::vector<point>> pieces;
    double total = 0;
    for (double d : dash) total += std::max(0.0, d);
    if (run.size() < 2 || !(total > 0) || !std::isfinite(total)) return pieces;
    // An odd count repeats the pattern with on and off swapped, as Cairo does: the whole
    // pattern comes round after two passes of it.
    const double cycle = dash.size() % 2 ? 2 * total : total;
    // Where in the pattern the walk is: dash[at], `left` of it to go, on or off; the piece being
    // drawn and its length (a dash of no length draws nothing).
    std::size_t at = 0;
    double left = std::max(0.0, dash[0]);
    bool on = true;
    std::vector<point> piece{run[0]};
    double piece_len = 0;
    const auto end_piece = [&](point p) {
        if (on && piece_len > 0) {
            if (p.x != piece.back().x || p.y != piece.back().y) piece.push_back(p);
            pieces.push_back(std::move(piece));
        }
        piece.assign(1, p);
        piece_len = 0;
    };
    const auto next_dash = [&] {
        on = !on;
        at = (at + 1) % dash.size();
        left = std::max(0.0, dash[at]);
    };
    for (std::size_t k = 1; k < run.size(); ++k) {
        const point a = run[k - 1], b = run[k];
        const double len = std::hypot(b.x - a.x, b.y - a.y);
        if (!std::isfinite(len)) {  // past a double's range: the run breaks there
            end_piece(b);
            continue;
        }
        const auto point_at = [&](double s) {
            const double f = len > 0 ? s / len : 0;
            return point{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
        };
        double done = 0;  // of this segment
        // Along [done, to]: the pattern's pieces there.
        const auto walk = [&](double to) {
            while (to - done > left) {
                done += left;
                piece_len += left;
                end_piece(point_at(done));
                next_dash();
            }
            left -= to - done;
            piece_len += to - done;
            done = to;
        };
        // Along [done, to], outside `within` and many patterns long: the pattern comes round
        // there in a few steps, and what it draws there shows nothing.
        const auto skip = [&](double to) {
            end_piece(point_at(done));
            for (double d = std::fmod(to - done, cycle); d > 0;) {
                if (d <= left) {
                    left -= d;
                    break;
                }
                d -= left;
                next_dash();
            }
            done = to;
            piece.assign(1, point_at(to));
        };
        const auto [t0, t1] = inside_box(a.x, a.y, b.x - a.x, b.y - a.y, within.x, within.y, within.x + within.w, within.y + within.h);
        const double s_in = t0 <= t1 ? t0 * len : len, s_out = t0 <= t1 ? t1 * len : len;
        if (s_in - done > 2 * cycle) skip(s_in);
        else walk(s_in);
        walk(s_out);
        if (len - s_out > 2 * cycle) skip(len);
        else walk(len);
        if (on && (b.x != piece.back().x || b.y != piece.back().y)) piece.push_back(b);
    }
    end_piece(run.back());
    return pieces;
}

}  // namespace kyvadlo::render
