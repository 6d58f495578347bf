// A shaded 3-D surface z(x, y) with a mesh, an axes box, ticks and a horizontal cutting plane
// (Figure 4.2), drawn with the painter's algorithm: cells of the surface and of the plane are
// sorted back to front and filled in that order.
#include "render/draw_parts.hpp"
#include "render/ticks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace kyvadlo::render::detail {

namespace {

struct vec3 {
    double x, y, z;
};

struct camera {
    double ca, sa, ce, se;  // cos/sin of azimuth and elevation
    // Screen coordinates (right, up) and depth (larger: nearer the viewer) of a point of the
    // unit box, MATLAB's view(az, el) convention.
    double sx(vec3 p) const { return p.x * ca + p.y * sa; }
    double sy(vec3 p) const { return -p.x * sa * se + p.y * ca * se + p.z * ce; }
    double depth(vec3 p) const { return p.x * sa * ce - p.y * ca * ce + p.z * se; }
};

struct piece {
    std::vector<vec3> poly;
    double depth = 0;
    color fill;
    std::vector<std::pair<vec3, vec3>> mesh;  // mesh segments on this piece
};

vec3 lerp(vec3 a, vec3 b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)}; }

// The part of a polygon with z <= h (below) or z >= h (above): Sutherland-Hodgman on one plane.
std::vector<vec3> clip_z(const std::vector<vec3>& poly, double h, bool below) {
    std::vector<vec3> out;
    auto inside = [&](const vec3& p) { return below ? p.z <= h : p.z >= h; };
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const vec3& a = poly[i];
        const vec3& b = poly[(i + 1) % poly.size()];
        if (inside(a)) out.push_back(a);
        if (inside(a) != inside(b)) out.push_back(lerp(a, b, (h - a.z) / (b.z - a.z)));
    }
    return out;
}

bool clip_segment_z(vec3& a, vec3& b, double h, bool below) {
    auto inside = [&](const vec3& p) { return below ? p.z <= h : p.z >= h; };
    if (!inside(a) && !inside(b)) return false;
    if (inside(a) && inside(b)) return true;
    const vec3 m = lerp(a, b, (h - a.z) / (b.z - a.z));
    if (inside(a)) b = m;
    else a = m;
    return true;
}

}  // namespace

void draw_surface3d(cairo_t* cr, const surface_layer& s, const rect& area, const style& st) {
    const auto& g = s.grid;
    const double pi = 3.141592653589793;
    const camera cam{std::cos(s.azimuth_deg * pi / 180), std::sin(s.azimuth_deg * pi / 180),
                     std::cos(s.elevation_deg * pi / 180), std::sin(s.elevation_deg * pi / 180)};
    const double zh = 0.75;  // box height relative to its unit width and depth
    auto box = [&](double x, double y, double z) {
        return vec3{(x - g.x0) / (g.x1 - g.x0) - 0.5, (y - g.y0) / (g.y1 - g.y0) - 0.5,
                    zh * ((std::clamp(z, s.z_min, s.z_max) - s.z_min) / (s.z_max - s.z_min) - 0.5)};
    };
    // Fit the box's projection into the area, leaving room for tick and axis labels.
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    for (int c = 0; c < 8; ++c) {
        const vec3 p{(c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 * zh : -0.5 * zh};
        xmin = std::min(xmin, cam.sx(p));
        xmax = std::max(xmax, cam.sx(p));
        ymin = std::min(ymin, cam.sy(p));
        ymax = std::max(ymax, cam.sy(p));
    }
    const double room = 3.2 * st.font_size_pt;
    const double scale = std::min((area.w - 2 * room) / (xmax - xmin), (area.h - 2 * room) / (ymax - ymin));
    const double cx = area.x + 0.5 * area.w - scale * 0.5 * (xmin + xmax);
    const double cy = area.y + 0.5 * area.h + scale * 0.5 * (ymin + ymax);
    auto page = [&](vec3 p) { return point{cx + scale * cam.sx(p), cy - scale * cam.sy(p)}; };
    auto move = [&](vec3 p) { const point q = page(p); cairo_move_to(cr, q.x, q.y); };
    auto lineto = [&](vec3 p) { const point q = page(p); cairo_line_to(cr, q.x, q.y); };

    // Back planes of the box: the floor and the two walls facing the viewer.
    const double bx = cam.sa * cam.ce > 0 ? -0.5 : 0.5;  // the x-wall farther from the viewer
    const double by = -cam.ca * cam.ce > 0 ? -0.5 : 0.5;
    const double z0 = -0.5 * zh, z1 = 0.5 * zh;
    set_color(cr, st.foreground);
    cairo_set_line_width(cr, 0.5 * st.axis_width_pt);
    cairo_set_dash(cr, nullptr, 0, 0);
    move({-0.5, -0.5, z0}); lineto({0.5, -0.5, z0}); lineto({0.5, 0.5, z0}); lineto({-0.5, 0.5, z0});
    cairo_close_path(cr);
    move({bx, -0.5, z0}); lineto({bx, -0.5, z1}); lineto({bx, 0.5, z1}); lineto({bx, 0.5, z0});
    move({-0.5, by, z0}); lineto({-0.5, by, z1}); lineto({0.5, by, z1}); lineto({0.5, by, z0});
    cairo_stroke(cr);

    // Cells of the surface, split at the cutting plane. Seen from above (elevation > 0), every
    // part below the plane lies behind it and every part above it in front: the parts below are
    // drawn (back to front), then the translucent plane, then the parts above.
    const int every = std::max(1, s.mesh_every);
    auto xv = [&](int i) { return g.x0 + (g.x1 - g.x0) * i / (g.nx - 1); };
    auto yv = [&](int j) { return g.y0 + (g.y1 - g.y0) * j / (g.ny - 1); };
    auto zv = [&](int i, int j) { return g.values[std::size_t(j) * g.nx + i]; };
    const double plane_h = s.plane_z ? zh * ((std::clamp(*s.plane_z, s.z_min, s.z_max) - s.z_min) / (s.z_max - s.z_min) - 0.5) : 1e9;
    const vec3 light{0.3, -0.5, 0.8};
    std::vector<piece> below, above;
    for (int j = 0; j + 1 < g.ny; ++j)
        for (int i = 0; i + 1 < g.nx; ++i) {
            const std::vector<vec3> quad{box(xv(i), yv(j), zv(i, j)), box(xv(i + 1), yv(j), zv(i + 1, j)),
                                         box(xv(i + 1), yv(j + 1), zv(i + 1, j + 1)), box(xv(i), yv(j + 1), zv(i, j + 1))};
            const vec3 a{quad[2].x - quad[0].x, quad[2].y - quad[0].y, quad[2].z - quad[0].z};
            const vec3 b{quad[3].x - quad[1].x, quad[3].y - quad[1].y, quad[3].z - quad[1].z};
            const vec3 n{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
            const double lambert = std::fabs(n.x * light.x + n.y * light.y + n.z * light.z) /
                                   (std::hypot(n.x, n.y, n.z) * std::hypot(light.x, light.y, light.z));
            const double zmean = 0.25 * (zv(i, j) + zv(i + 1, j) + zv(i + 1, j + 1) + zv(i, j + 1));
            const color base = sample(st.map, (zmean - s.z_min) / (s.z_max - s.z_min));
            const double k = 0.55 + 0.45 * lambert;
            std::vector<std::pair<vec3, vec3>> mesh;
            if (i % every == 0) mesh.push_back({quad[0], quad[3]});
            if (j % every == 0) mesh.push_back({quad[0], quad[1]});
            if (i + 2 == g.nx) mesh.push_back({quad[1], quad[2]});
            if (j + 2 == g.ny) mesh.push_back({quad[3], quad[2]});
            for (bool is_below : {true, false}) {
                piece pc;
                pc.poly = clip_z(quad, plane_h, is_below);
                if (pc.poly.size() < 3) continue;
                vec3 m{0, 0, 0};
                for (const auto& p : pc.poly) m = {m.x + p.x, m.y + p.y, m.z + p.z};
                const double inv = 1.0 / double(pc.poly.size());
                pc.depth = cam.depth({m.x * inv, m.y * inv, m.z * inv});
                pc.fill = {base.r * k, base.g * k, base.b * k, 1.0};
                for (auto seg : mesh)
                    if (clip_segment_z(seg.first, seg.second, plane_h, is_below)) pc.mesh.push_back(seg);
                (is_below ? below : above).push_back(std::move(pc));
            }
        }
    auto draw_pieces = [&](std::vector<piece>& pieces) {
        std::stable_sort(pieces.begin(), pieces.end(), [](const piece& a, const piece& b) { return a.depth < b.depth; });
        for (const auto& pc : pieces) {
            // Each cell grown by 0.2 pt about its centre closes the seams between neighbours
            // without a second (stroked) path per cell.
            std::vector<point> q;
            point c{0, 0};
            for (const auto& p : pc.poly) {
                q.push_back(page(p));
                c.x += q.back().x / double(pc.poly.size());
                c.y += q.back().y / double(pc.poly.size());
            }
            for (std::size_t k = 0; k < q.size(); ++k) {
                const double dx = q[k].x - c.x, dy = q[k].y - c.y, n = std::hypot(dx, dy);
                const point g2 = n > 0 ? point{q[k].x + 0.2 * dx / n, q[k].y + 0.2 * dy / n} : q[k];
                if (k == 0) cairo_move_to(cr, g2.x, g2.y);
                else cairo_line_to(cr, g2.x, g2.y);
            }
            cairo_close_path(cr);
            set_color(cr, pc.fill);
            cairo_fill(cr);
            if (pc.mesh.empty()) continue;
            set_color(cr, {0.1, 0.1, 0.1, 0.55});
            cairo_set_line_width(cr, 0.25 * st.line_width_pt);
            for (const auto& [a, b] : pc.mesh) {
                move(a);
                lineto(b);
            }
            cairo_stroke(cr);
        }
    };
    draw_pieces(below);
    if (s.plane_z) {
        move({-0.5, -0.5, plane_h});
        lineto({0.5, -0.5, plane_h});
        lineto({0.5, 0.5, plane_h});
        lineto({-0.5, 0.5, plane_h});
        cairo_close_path(cr);
        set_color(cr, {0.55, 0.6, 0.68, 0.5});
        cairo_fill_preserve(cr);
        set_color(cr, {0.3, 0.33, 0.4, 0.9});
        cairo_set_line_width(cr, 0.5 * st.axis_width_pt);
        cairo_stroke(cr);
    }
    draw_pieces(above);

    // Ticks and labels along the front edges of the floor and a vertical edge.
    const font tf = tick_font(st), bf = body_font(st);
    const double fy = -by, fx = -bx;  // the front edges
    set_color(cr, st.foreground);
    axis ax{g.x0, g.x1, axis_scale::linear, s.x_ticks, ""}, ay{g.y0, g.y1, axis_scale::linear, s.y_ticks, ""};
    axis az{s.z_min, s.z_max, axis_scale::linear, tick_kind::automatic, ""};
    auto out_dir = [&](vec3 from, vec3 to) {
        const point a = page(from), b = page(to);
        const double dx = b.x - a.x, dy = b.y - a.y, n = std::hypot(dx, dy);
        return point{dx / n, dy / n};
    };
    const point dx_out = out_dir({0, 0, z0}, {0, fy, z0});
    for (const auto& t : make_ticks(ax, 5, decimal_of(st))) {
        const vec3 p{(t.value - g.x0) / (g.x1 - g.x0) - 0.5, fy, z0};
        const point q = page(p);
        draw_text(cr, t.label, tf, st.foreground, q.x + 0.8 * st.tick_font_size_pt * dx_out.x,
                  q.y + 0.8 * st.tick_font_size_pt * dx_out.y, 0.5, 0.5);
    }
    const point dy_out = out_dir({0, 0, z0}, {fx, 0, z0});
    for (const auto& t : make_ticks(ay, 5, decimal_of(st))) {
        const vec3 p{fx, (t.value - g.y0) / (g.y1 - g.y0) - 0.5, z0};
        const point q = page(p);
        draw_text(cr, t.label, tf, st.foreground, q.x + 0.9 * st.tick_font_size_pt * dy_out.x,
                  q.y + 0.9 * st.tick_font_size_pt * dy_out.y, 0.5, 0.5);
    }
    // z ticks on the left-most vertical edge of the box.
    vec3 zedge{-0.5, -0.5, 0};
    for (double ex : {-0.5, 0.5})
        for (double ey : {-0.5, 0.5})
            if (page({ex, ey, 0}).x < page(zedge).x) zedge = {ex, ey, 0};
    for (const auto& t : make_ticks(az, 5, decimal_of(st))) {
        const vec3 p{zedge.x, zedge.y, zh * ((t.value - s.z_min) / (s.z_max - s.z_min) - 0.5)};
        const point q = page(p);
        draw_text(cr, t.label, tf, st.foreground, q.x - 0.5 * st.tick_font_size_pt, q.y, 1.0, 0.5);
    }
    const point xl = page({0, fy, z0}), yl = page({fx, 0, z0});
    draw_text(cr, s.x_label, bf, st.foreground, xl.x + 2.6 * st.font_size_pt * dx_out.x, xl.y + 2.6 * st.font_size_pt * dx_out.y, 0.5, 0.5);
    draw_text(cr, s.y_label, bf, st.foreground, yl.x + 2.6 * st.font_size_pt * dy_out.x, yl.y + 2.6 * st.font_size_pt * dy_out.y, 0.5, 0.5);
    const point zl = page({zedge.x, zedge.y, 0});
    draw_text(cr, s.z_label, bf, st.foreground, zl.x - 2.6 * st.font_size_pt, zl.y, 0.5, 0.5, 1.5707963267948966);
    if (s.plane_z && !s.plane_label.empty()) {
        // Beside the plane's corner nearest the right of the picture.
        vec3 corner{-0.5, -0.5, plane_h};
        for (double ex : {-0.5, 0.5})
            for (double ey : {-0.5, 0.5})
                if (page({ex, ey, plane_h}).x > page(corner).x) corner = {ex, ey, plane_h};
        const point pl = page(corner);
        draw_text(cr, s.plane_label, bf, st.foreground, pl.x + 0.4 * st.font_size_pt, pl.y, 0.0, 0.5);
    }
}

}  // namespace kyvadlo::render::detail
