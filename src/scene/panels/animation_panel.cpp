#include "scene/panels/animation_panel.hpp"

#include "render/ticks.hpp"
#include "sim/models.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

render::color with_alpha(render::color c, double a) {
    c.a = a;
    return c;
}

// Cairo's cost grows with the number of paths stroked, so a trail is 16 paths, not a path a segment.
void add_trail(render::panel& out, const std::vector<render::point>& pts, render::color c, double width) {
    const int bins = 16;
    const std::size_t n = pts.size();
    if (n < 2) return;
    for (int b = 0; b < bins; ++b) {
        const std::size_t i0 = n * b / bins, i1 = std::min(n - 1, n * (b + 1) / bins);
        if (i1 <= i0) continue;
        render::line_layer l;
        l.lines.push_back(render::polyline(pts.begin() + long(i0), pts.begin() + long(i1) + 1));
        l.s.c = with_alpha(c, 0.85 * (b + 1) / bins);
        l.s.width_pt = width;
        l.s.dash_pt = std::vector<double>{};
        out.layers.emplace_back(std::move(l));
    }
}

void add_motions(const panel_plan& pp, const std::vector<std::array<double, 4>>& starts, std::vector<sim::motion>& motions) {
    for (const auto& m0 : starts) motions.push_back({pp.m, {m0[0], m0[1], m0[2], m0[3]}, {}});
}

bool always(const panel_spec&) { return true; }

namespace {

// Bob positions in the panel's data coordinates (y up): simple, or upper and lower bob.
render::point bob1(const sim::model& m, const sim::state4& x) {
    const double l = m.is_double() ? m.l1 : m.l;
    return {l * std::sin(x[0]), -l * std::cos(x[0])};
}
render::point bob2(const sim::model& m, const sim::state4& x) {
    const render::point b = bob1(m, x);
    return {b.x + m.l2 * std::sin(x[2]), b.y - m.l2 * std::cos(x[2])};
}

}  // namespace

void draw_pendulums(const frame_view& f, const panel_plan& pp, render::panel& out) {
    const panel_spec& p = *pp.spec;
    const render::style& st = f.sc.style;
    const auto& xs = f.xs;
    const long long k = f.k;
    // The pendulum at a fixed scale, pivot in the middle, y up.
    const double r = 1.12 * pp.reach;
    out.x = {-r, r, render::axis_scale::linear, render::tick_kind::automatic, ""};
    out.y = {-r, r, render::axis_scale::linear, render::tick_kind::automatic, ""};
    out.equal_aspect = true;
    out.frame = false;
    if (f.fixed) {
        render::line_layer vertical;
        vertical.lines.push_back({{0, 0}, {0, -pp.reach}});
        vertical.s.c = st.grid_color;
        vertical.s.dash_pt = std::vector<double>{4, 4};
        vertical.s.width_pt = st.axis_width_pt;
        out.layers.emplace_back(std::move(vertical));
    }
    out.fixed_layers = out.layers.size();
    const double bob_pt = 0.075 * std::min(f.sc.width_pt * p.position[2], f.sc.height_pt * p.position[3]);
    for (std::size_t m = 0; m < pp.motion_count; ++m) {
        const std::size_t id = pp.first_motion + m;
        const bool fan = p.fan_count > 0;
        const render::color c = fan ? render::sample(st.map, double(m) / double(pp.motion_count - 1))
                                    : st.palette[(m + 1) % st.palette.size()];
        const bool two = pp.m.is_double();
        std::vector<render::point> t1, t2;
        for (long long i = f.first; i <= k; ++i) {
            if (i < k && f.times[std::size_t(i)] == f.times[std::size_t(i) + 1]) continue;  // a hold's repeated frames: one point
            t1.push_back(bob1(pp.m, xs(id, i)));
            if (two) t2.push_back(bob2(pp.m, xs(id, i)));
        }
        if (two && !fan) add_trail(out, t1, st.palette[(m + 2) % st.palette.size()], 1.2 * st.line_width_pt);
        add_trail(out, two ? t2 : t1, c, (fan ? 0.5 : 1.2) * st.line_width_pt);
        const auto& x = xs(id, k);
        render::line_layer rod;
        rod.lines.push_back(two ? render::polyline{{0, 0}, bob1(pp.m, x), bob2(pp.m, x)} : render::polyline{{0, 0}, bob1(pp.m, x)});
        rod.s.c = fan ? render::color{c.r, c.g, c.b, 0.5} : st.foreground;
        rod.s.width_pt = (fan ? 0.8 : 2.2) * st.line_width_pt;
        rod.s.dash_pt = std::vector<double>{};
        out.layers.emplace_back(std::move(rod));
        render::line_layer bobs;
        bobs.line = false;
        bobs.marker = render::marker_kind::circle;
        bobs.marker_size_pt = fan ? 0.35 * bob_pt : bob_pt;
        bobs.s.c = c;
        bobs.lines.push_back(two ? render::polyline{bob1(pp.m, x), bob2(pp.m, x)} : render::polyline{bob1(pp.m, x)});
        out.layers.emplace_back(std::move(bobs));
    }
    // Overlay: the model's parameters and the first motion's energy.
    if (pp.motion_count > 0 && p.fan_count == 0) {
        render::text_layer info;
        info.at = {-r * 0.97, -r * 0.97};
        info.anchor_x = 0;
        info.anchor_y = 1;
        const double e = sim::energy(pp.m, xs(pp.first_motion, k));
        info.markup = render::figure_number(pp.m.is_double()
                          ? fmt::format("<i>m</i><sub>1</sub> = {:g} kg, <i>m</i><sub>2</sub> = {:g} kg, <i>l</i><sub>1</sub> = {:g} m, <i>l</i><sub>2</sub> = {:g} m\n<i>E</i> = {:.4f} J",
                                        pp.m.m1, pp.m.m2, pp.m.l1, pp.m.l2, e)
                          : fmt::format("<i>l</i> = {:g} m, <i>g</i> = {:g} m/s², <i>c</i> = {:g} 1/s\n<i>H</i> = {:.4f} 1/s²", pp.m.l, pp.m.g, pp.m.c, e),
                                           render::decimal_of(st));
        info.size_pt = 0.8 * st.font_size_pt;
        out.layers.emplace_back(std::move(info));
    }
    render::line_layer pivot;
    pivot.line = false;
    pivot.marker = render::marker_kind::square;
    pivot.marker_size_pt = 0.4 * bob_pt;
    pivot.s.c = st.foreground;
    pivot.lines.push_back({{0, 0}});
    out.layers.emplace_back(std::move(pivot));
}

}  // namespace kyvadlo::scene::panels
