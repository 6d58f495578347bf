// Rig diagrams of the simple (Figure 2.1) and double (Figure 5.1) pendulum.
#include "render/draw_parts.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace kyvadlo::render::detail {

namespace {

std::string label(const rig_layer& r, const std::string& key) {
    if (auto it = r.labels.find(key); it != r.labels.end()) return it->second;
    static const std::map<std::string, std::string> defaults{
        {"O", "O"}, {"R", "R"}, {"l", "<i>l</i>"}, {"m", "<i>m</i>"}, {"phi", "<i>φ</i>"},
        {"gamma", "<i>γ</i>"}, {"Fg", "<i>F</i><sub>g</sub>"}, {"FgR", "<i>F</i><sub>gR</sub>"},
        {"FgT", "<i>F</i><sub>gT</sub>"}, {"T", "<i>T</i>"}, {"x", "<i>x</i>"}, {"y", "<i>y</i>"},
        {"l1", "<i>l</i><sub>1</sub>"}, {"l2", "<i>l</i><sub>2</sub>"},
        {"m1", "<i>m</i><sub>1</sub>"}, {"m2", "<i>m</i><sub>2</sub>"}};
    const auto it = defaults.find(key);
    return it == defaults.end() ? key : it->second;
}

struct canvas {
    cairo_t* cr;
    const style& st;
    double ox, oy, scale;  // pivot position (pt) and pt per metre
    point at(double x, double y) const { return {ox + scale * x, oy + scale * y}; }
};

void line(cairo_t* cr, point a, point b) {
    cairo_move_to(cr, a.x, a.y);
    cairo_line_to(cr, b.x, b.y);
    cairo_stroke(cr);
}

void vector_arrow(const canvas& c, point from, point to, double width) {
    set_color(c.cr, c.st.foreground);
    cairo_set_dash(c.cr, nullptr, 0, 0);
    cairo_set_line_width(c.cr, width);
    const double dx = to.x - from.x, dy = to.y - from.y, n = std::hypot(dx, dy);
    const double head = 1.4 * c.st.arrow_size_pt;
    line(c.cr, from, {to.x - 0.6 * head * dx / n, to.y - 0.6 * head * dy / n});
    arrow_head(c.cr, to, dx, dy, head);
}

void dashed(const canvas& c, point a, point b) {
    const double d[] = {3.0, 2.0};
    set_color(c.cr, c.st.foreground);
    cairo_set_line_width(c.cr, 0.6 * c.st.axis_width_pt);
    cairo_set_dash(c.cr, d, 2, 0);
    line(c.cr, a, b);
    cairo_set_dash(c.cr, nullptr, 0, 0);
}

// Arc from the downward vertical to angle `ang` about `centre` (page), radius r, with label.
void angle_arc(const canvas& c, point centre, double r, double ang, const std::string& markup) {
    set_color(c.cr, c.st.foreground);
    cairo_set_line_width(c.cr, 0.7 * c.st.axis_width_pt);
    cairo_set_dash(c.cr, nullptr, 0, 0);
    // Page angle of the downward vertical is +pi/2 (y down); counter-clockwise positive phi
    // moves the bob to +x, i.e. towards page angle 0.
    const double a0 = 1.5707963267948966, a1 = a0 - ang;
    cairo_new_path(c.cr);
    if (ang >= 0) cairo_arc_negative(c.cr, centre.x, centre.y, r, a0, a1);
    else cairo_arc(c.cr, centre.x, centre.y, r, a0, a1);
    cairo_stroke(c.cr);
    const double am = 0.5 * (a0 + a1), lr = r + 0.9 * c.st.font_size_pt;
    draw_text(c.cr, markup, body_font(c.st), c.st.foreground, centre.x + lr * std::cos(am),
              centre.y + lr * std::sin(am), 0.5, 0.5);
}

void pivot(const canvas& c, point o) {
    const double w = 2.2 * c.st.font_size_pt;
    set_color(c.cr, c.st.foreground);
    cairo_set_line_width(c.cr, c.st.axis_width_pt * 1.3);
    line(c.cr, {o.x - w, o.y}, {o.x + w, o.y});
    cairo_set_line_width(c.cr, 0.6 * c.st.axis_width_pt);
    for (double x = -w; x < w; x += 0.28 * c.st.font_size_pt) line(c.cr, {o.x + x, o.y}, {o.x + x + 4, o.y - 4});
    cairo_new_sub_path(c.cr);
    cairo_arc(c.cr, o.x, o.y, 1.6, 0, 6.283185307179586);
    cairo_fill(c.cr);
}

void bob(const canvas& c, point p, double radius) {
    cairo_new_path(c.cr);
    cairo_arc(c.cr, p.x, p.y, radius, 0, 6.283185307179586);
    set_color(c.cr, c.st.palette.size() > 1 ? c.st.palette[1] : c.st.foreground);
    cairo_fill_preserve(c.cr);
    set_color(c.cr, c.st.foreground);
    cairo_set_line_width(c.cr, 0.6 * c.st.axis_width_pt);
    cairo_stroke(c.cr);
}

void rod(const canvas& c, point a, point b) {
    set_color(c.cr, c.st.foreground);
    cairo_set_dash(c.cr, nullptr, 0, 0);
    cairo_set_line_width(c.cr, 1.3 * c.st.line_width_pt);
    line(c.cr, a, b);
}

// A label beside a segment at fraction f of its length, offset to its left-hand normal by `off` pt.
void side_label(const canvas& c, point a, point b, double f, double off, const std::string& markup) {
    const double dx = b.x - a.x, dy = b.y - a.y, n = std::hypot(dx, dy);
    draw_text(c.cr, markup, body_font(c.st), c.st.foreground, a.x + f * dx + off * dy / n,
              a.y + f * dy - off * dx / n, 0.5, 0.5);
}

// Scale and pivot position that fit the content's bounding box (metres, y down, pivot at the
// origin) into the area with `pad` pt left around it for labels, centred.
canvas fit(cairo_t* cr, const style& st, const rect& area, const std::vector<point>& content, double pad) {
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    for (const auto& p : content) {
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    }
    const double scale = std::min((area.w - 2 * pad) / (x1 - x0), (area.h - 2 * pad) / (y1 - y0));
    const double ox = area.x + 0.5 * area.w - scale * 0.5 * (x0 + x1);
    const double oy = area.y + 0.5 * area.h - scale * 0.5 * (y0 + y1);
    return canvas{cr, st, ox, oy, scale};
}

void axes(const canvas& c, const rig_layer& r, point o, double len) {
    vector_arrow(c, o, {o.x + len, o.y}, 0.8 * c.st.axis_width_pt);
    vector_arrow(c, o, {o.x, o.y + 1.12 * len}, 0.8 * c.st.axis_width_pt);
    const font f = body_font(c.st);
    draw_text(c.cr, label(r, "x"), f, c.st.foreground, o.x + len, o.y - 0.4 * c.st.font_size_pt, 1.0, 1.0);
    draw_text(c.cr, label(r, "y"), f, c.st.foreground, o.x - 0.5 * c.st.font_size_pt, o.y + 1.12 * len, 1.0, 1.0);
}

void simple_rig(cairo_t* cr, const rig_layer& r, const rect& area, const style& st) {
    // Fit the rod, the axes, the forces below the bob and their labels into the area.
    const double l = r.l1, phi = r.phi;
    const double ux = std::sin(phi), uy = std::cos(phi), fg = 0.55 * l;
    const double radial = fg * uy, tangential = fg * ux;
    std::vector<point> content{{0, 0}, {0, 1.1 * l}, {l * ux, l * uy}, {l * ux, l * uy + fg},
                               {l * ux + radial * ux, l * uy + radial * uy},
                               {l * ux - tangential * uy, l * uy + tangential * ux}, {-0.15 * l, 0}};
    if (r.axes) content.push_back({0.55 * l, 0});
    const canvas c = fit(cr, st, area, content, 2.6 * st.font_size_pt);
    const double scale = c.scale;
    const point o = c.at(0, 0), rp = c.at(0, l), m = c.at(l * std::sin(phi), l * std::cos(phi));
    pivot(c, o);
    dashed(c, o, {rp.x, rp.y + 0.1 * scale * l});
    if (r.axes) axes(c, r, o, 0.55 * scale * l);
    rod(c, o, m);
    side_label(c, o, m, 0.62, -0.9 * st.font_size_pt * (phi >= 0 ? 1 : -1), label(r, "l"));
    angle_arc(c, o, 0.32 * scale * l, phi, label(r, "phi"));
    const font f = body_font(st);
    draw_text(cr, label(r, "O"), f, st.foreground, o.x - 0.6 * st.font_size_pt, o.y + 0.3 * st.font_size_pt, 1.0, 0.0);
    cairo_new_path(cr);
    cairo_arc(cr, rp.x, rp.y, 1.5, 0, 6.283185307179586);
    cairo_fill(cr);
    draw_text(cr, label(r, "R"), f, st.foreground, rp.x - 0.5 * st.font_size_pt, rp.y + 0.2 * st.font_size_pt, 1.0, 0.0);
    if (r.forces) {
        // Gravity (length 0.55 l) and its parts along the rod (radial) and across it (tangential).
        const point gr = c.at(l * ux, l * uy);
        auto from_bob = [&](double dx, double dy) { return point{gr.x + scale * dx, gr.y + scale * dy}; };
        const point p_fg = from_bob(0, fg);
        const point p_fgr = from_bob(radial * ux, radial * uy);
        const point p_fgt = from_bob(-tangential * uy, tangential * ux);  // towards the rest point
        const point p_t = from_bob(-radial * ux, -radial * uy);
        dashed(c, p_fgr, p_fg);
        dashed(c, p_fgt, p_fg);
        vector_arrow(c, gr, p_fg, 1.1 * st.line_width_pt);
        vector_arrow(c, gr, p_fgr, 0.9 * st.line_width_pt);
        vector_arrow(c, gr, p_fgt, 0.9 * st.line_width_pt);
        vector_arrow(c, gr, p_t, 0.9 * st.line_width_pt);
        const double off = 0.7 * st.font_size_pt;
        draw_text(cr, label(r, "Fg"), f, st.foreground, p_fg.x + off, p_fg.y, 0.0, 0.5);
        draw_text(cr, label(r, "FgR"), f, st.foreground, p_fgr.x + off * ux, p_fgr.y + off * uy, 0.0, 0.0);
        draw_text(cr, label(r, "FgT"), f, st.foreground, p_fgt.x - off, p_fgt.y, 1.0, 0.5);
        draw_text(cr, label(r, "T"), f, st.foreground, p_t.x + off, p_t.y, 0.0, 0.5);
    }
    bob(c, m, 0.055 * scale * l);
    draw_text(cr, label(r, "m"), f, st.foreground, m.x + 0.09 * scale * l, m.y - 0.06 * scale * l, 0.0, 1.0);
}

void double_rig(cairo_t* cr, const rig_layer& r, const rect& area, const style& st) {
    const double l1 = r.l1, l2 = r.l2;
    const double x1 = l1 * std::sin(r.phi), y1 = l1 * std::cos(r.phi);
    std::vector<point> content{{0, 0}, {0, 1.05 * l1}, {x1, y1}, {x1, y1 + 0.8 * l2},
                               {x1 + l2 * std::sin(r.gamma), y1 + l2 * std::cos(r.gamma)}, {-0.15 * l1, 0}};
    if (r.axes) content.push_back({0.5 * l1, 0});
    const canvas c = fit(cr, st, area, content, 2.6 * st.font_size_pt);
    const double scale = c.scale;
    const point o = c.at(0, 0);
    const point m1 = c.at(l1 * std::sin(r.phi), l1 * std::cos(r.phi));
    const point m2 = {m1.x + scale * l2 * std::sin(r.gamma), m1.y + scale * l2 * std::cos(r.gamma)};
    pivot(c, o);
    if (r.axes) axes(c, r, o, 0.5 * scale * l1);
    dashed(c, o, {o.x, o.y + 1.05 * scale * l1});
    dashed(c, m1, {m1.x, m1.y + 0.8 * scale * l2});
    rod(c, o, m1);
    rod(c, m1, m2);
    side_label(c, o, m1, 0.6, -0.9 * st.font_size_pt, label(r, "l1"));
    side_label(c, m1, m2, 0.6, -0.9 * st.font_size_pt, label(r, "l2"));
    angle_arc(c, o, 0.3 * scale * l1, r.phi, label(r, "phi"));
    angle_arc(c, m1, 0.3 * scale * l2, r.gamma, label(r, "gamma"));
    const font f = body_font(st);
    draw_text(cr, label(r, "O"), f, st.foreground, o.x - 0.6 * st.font_size_pt, o.y + 0.3 * st.font_size_pt, 1.0, 0.0);
    const double rad = 0.05 * scale * std::min(l1, l2);
    bob(c, m1, rad);
    bob(c, m2, rad);
    draw_text(cr, label(r, "m1"), f, st.foreground, m1.x + 1.6 * rad, m1.y - 0.8 * rad, 0.0, 1.0);
    draw_text(cr, label(r, "m2"), f, st.foreground, m2.x + 1.6 * rad, m2.y, 0.0, 0.5);
}

}  // namespace

void draw_rig(cairo_t* cr, const rig_layer& r, const rect& area, const style& st) {
    cairo_save(cr);
    if (r.which == rig_layer::kind::simple) simple_rig(cr, r, area, st);
    else double_rig(cr, r, area, st);
    cairo_restore(cr);
}

}  // namespace kyvadlo::render::detail
