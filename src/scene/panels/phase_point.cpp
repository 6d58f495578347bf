#include "scene/panels/panel_unit.hpp"

#include "scene/build_figure.hpp"
#include "render/contour.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/trail_samples.hpp"
#include "sim/models.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::scene::panels {

namespace {
struct phase_point_options : motion_options {
    bool separatrix = false;  // highlight H = w^2
};


const key_decl cloud_count_key = integer_key("count", 10000, 4, 200000, "the cloud's states");

const key_decl& cloud_key() {
    static const key_decl cloud{"cloud", "table", "", "none", "", "a cloud of states, evenly spread over a rectangle, carried by the flow",
        {{"phi", "[min, max] of angles", "rad", "required", "min < max", "the cloud's φ range"},
                  {"v", "[min, max] of angular velocities", "rad/s", "required", "min < max", "the cloud's v range"},
                  cloud_count_key}};
    return cloud;
}

const key_decl separatrix_key = computed_boolean_key("separatrix", "true when the shown model is simple", "the separatrix, dashed");

void parse(const table_reader& r, panel_spec& p, phase_point_options& own, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angular_velocity, p.y);
    if (m.is_double()) r.fail("kind", "this panel needs a single-pendulum model");
    if (auto cl = r.table("cloud", key_names(cloud_key().keys))) {
        const auto ph = cl->quantities("phi", quantity::angle), v = cl->quantities("v", quantity::angular_velocity);
        if (ph.size() != 2 || v.size() != 2 || !(ph[1] > ph[0]) || !(v[1] > v[0]))
            cl->fail("phi", "expected phi = [min, max] and v = [min, max]");
        own.cloud = {ph[0], ph[1], v[0], v[1]};
        own.cloud_count = int(cl->integer(cloud_count_key));
    }
    own.motions = read_motions(r, false, own.cloud_count > 0);
    warn_starts_off_axes(r, p);
    own.trail = r.quantity(trail_key());
    own.trail_width = r.quantity(trail_width_key(), 0.0);
    own.model_kind = read_panel_model(r, m);
    own.separatrix = r.boolean(separatrix_key, own.model_kind.value_or(m.kind) == sim::model_kind::simple);
}

// The motions from the starts, and a cloud of starts on a grid over the given rectangle.
void plan(const scene& sc, const std::vector<double>& times, panel_plan& pp, const phase_point_options& own, std::vector<sim::motion>& motions) {
    const panel_spec& p = *pp.spec;
    pp.pt_x = sc.width_pt * p.position[2] / (p.x.max - p.x.min);
    pp.pt_y = sc.height_pt * p.position[3] / (p.y.max - p.y.min);
    pp.separatrix_gap_pt = separatrix_gap_pt(sc.style.line_width_pt, sc.style.line_width_pt);
    std::vector<std::array<double, 4>> starts = own.motions;
    if (own.cloud_count > 0) {
        const int side = int(std::ceil(std::sqrt(double(own.cloud_count))));
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i)
                starts.push_back({own.cloud[0] + (own.cloud[1] - own.cloud[0]) * (i + 0.5) / side,
                                  own.cloud[2] + (own.cloud[3] - own.cloud[2]) * (j + 0.5) / side, 0, 0});
    }
    add_motions(sc, times, pp, starts, motions);
}

// The level curve of each motion's start (its whole orbit when undamped), or 12 levels under a
// cloud (less those that would read as a doubled separatrix), and the separatrix.
void prepare(panel_plan& pp, const phase_point_options& own) {
    const panel_spec& p = *pp.spec;
    const render::grid2d g = energy_grid(pp.m, p, 500, 300);
    const bool sep = own.separatrix && pp.m.kind == sim::model_kind::simple;
    if (own.cloud_count > 0) {
        const auto [lo, hi] = std::minmax_element(g.values.begin(), g.values.end());
        for (int k = 1; k <= 12; ++k) {
            const double h = *lo + (*hi - *lo) * k / 13.0;
            if (sep && hugs_separatrix(h, pp.m.omega(), pp.pt_x, pp.pt_y, pp.separatrix_gap_pt)) continue;
            for (auto& c : render::contour_lines(g, h)) pp.static_curves.push_back(std::move(c));
        }
    } else if (!pp.m.is_damped() || (pp.m.c == 0 && !pp.m.is_driven()))  // a driven motion leaves its level curve
        for (const auto& m0 : own.motions)
            for (auto& c : render::contour_lines(g, sim::energy(pp.m, {m0[0], m0[1], 0, 0}))) pp.static_curves.push_back(std::move(c));
    if (sep) pp.separatrix = separatrix_curves(pp.m.omega(), p.x.min, p.x.max, 800);
}

void draw_frame(const frame_view& f, const panel_plan& pp, const phase_point_options& own, render::panel& out) {
    const panel_spec& p = *pp.spec;
    const render::style& st = f.sc.style;
    const auto& xs = f.xs;
    const long long k = f.k;
    out.x = detail::drawn_axis(p.x);
    out.y = detail::drawn_axis(p.y);
    if (f.fixed) {
        render::line_layer orbit;
        orbit.lines = pp.static_curves;
        orbit.s.c = with_alpha(st.foreground, 0.45);
        orbit.s.dash_pt = std::vector<double>{};
        out.layers.emplace_back(std::move(orbit));
        if (!pp.separatrix.empty()) {
            render::line_layer sep;
            sep.lines = pp.separatrix;
            sep.s.c = with_alpha(st.highlight, 0.8);
            sep.s.dash_pt = std::vector<double>{4, 3};
            out.layers.emplace_back(std::move(sep));
        }
    }
    const std::size_t still = out.layers.size();
    if (own.cloud_count > 0) {
        // The cloud: one marker per point, coloured by where it started.
        const std::size_t n = pp.motion_count;
        const auto now = xs.at(k);
        const int bins = 8;
        for (int b = 0; b < bins; ++b) {
            render::line_layer cloud;
            cloud.line = false;
            cloud.marker = render::marker_kind::square;
            cloud.marker_size_pt = 1.3;
            cloud.s.c = render::sample(st.map, (b + 0.5) / bins);
            render::polyline pts;
            pts.reserve(n / bins + 1);
            for (std::size_t m = n * b / bins; m < n * (b + 1) / bins; ++m) {
                const sim::state4 x = now(pp.first_motion + m);
                pts.push_back({x[0], x[1]});
            }
            cloud.lines.push_back(std::move(pts));
            out.layers.emplace_back(std::move(cloud));
        }
    }
    for (std::size_t m = 0; m < pp.motion_count && own.cloud_count == 0; ++m) {
        const std::size_t id = pp.first_motion + m;
        // Pixels per data unit: of the panel's share of the frame, which its plot is within.
        const render::point px{f.sc.video.width * p.position[2] / (p.x.max - p.x.min),
                               f.sc.video.height * p.position[3] / (p.y.max - p.y.min)};
        const std::vector<render::point> trail = trail_points(
            xs, id, f.first, k, f.times, [&](const sim::state4& x) { return phase_rates(pp.m, x); },
            [](const sim::state4& x) { return render::point{x[0], x[1]}; }, px);
        const render::color c = st.palette[(pp.colours[m] + 1) % st.palette.size()];
        add_trail(out, trail, c, trail_width(f, own, 1.6), st);
        render::line_layer pt;
        pt.line = false;
        pt.marker = render::marker_kind::circle;
        pt.marker_size_pt = 4.5 * st.line_width_pt;
        pt.s.c = c;
        pt.lines.push_back({trail.back()});
        out.layers.emplace_back(std::move(pt));
    }
    mark_moving(out, still);
}

// A cloud draws one marker a point and no trail: 1 s kept for 20 000 points would hold 60 frames
// of all of them (66 MB at 60 fps).
bool keeps_trail(const panel_spec&, const phase_point_options& own) { return own.cloud_count == 0; }

}  // namespace

const panel_unit& phase_point_unit() {
    static const panel_unit u = make_unit(kind<phase_point_options>{
        .animated = true,
        .axes = true,
        .also_driven = true,
        .decl = {"phase-point", "Animation: states moving along their level curves of H in the phase plane, with trails.",
         {x_phase_key(), y_phase_key(), {"starts", "array of [φ0, v0]", "rad, rad/s", "required unless cloud", "", "one moving point per start"}, trail_key(), trail_width_key(),
          separatrix_key, panel_model_key(),
          cloud_key()},
         "[video]\nsize = [320, 240]\nduration = \"1s\"\n\n[[panel]]\nkind = \"phase-point\"\nstarts = [[\"160deg\", 0]]\n"
         "trail = \"0.5s\"\nseparatrix = true\nmodel = \"simple\"\ncloud = { phi = [-1, 1], v = [-1, 1], count = 100 }\n"
         "x = { range = [\"-pi\", \"pi\"], ticks = \"pi\" }\ny = { range = [-7, 7] }\n",
         "img/01-large-amplitude.png"},
        .parse = parse, .steps = motion_steps, .pixels_per_radian = x_axis_pixels_per_radian, .plan = plan, .prepare = prepare, .draw_frame = draw_frame, .keeps_trail = keeps_trail});
    return u;
}

}  // namespace kyvadlo::scene::panels
