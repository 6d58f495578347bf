// Animation: the driven pendulum's stroboscopic points appearing at t = 2 pi n / W as the video
// passes them, over its moving phase point; with [model] drive_steps, each step's points after
// that step's transient, so that the picture follows the attractor as the drive is turned.
#include "scene/panels/stroboscope_trace.hpp"

#include "scene/panels/panel_unit.hpp"

#include "scene/build_figure.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/driven_panels.hpp"
#include "scene/limits.hpp"
#include "sim/drive_steps.hpp"
#include "sim/driven.hpp"

#include <cmath>
#include <numbers>

namespace kyvadlo::scene::panels {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;

key_decl start_key() {
    return {"start", "[φ0, φ̇0]", "rad, rad/s", "[0, 0]", "", "where the motion starts"};
}
key_decl step_transient_key() {
    return integer_key("transient", 40, 0, 100000,
                       "drive periods after the start and after each of [model] drive_steps whose points are left out, for the "
                       "motion to settle on its attractor");
}

void parse(const table_reader& r, panel_spec& p, stroboscope_trace_options& own, const sim::model& m) {
    std::array<double, 2> start{0, 0};
    if (const auto* n = r.node("start")) start = read_driven_start(r, *n, "start");
    own.motions = {{start[0], start[1], 0, 0}};
    try {
        sim::validate(m, {start[0], start[1]});
    } catch (const value_error& e) {
        r.fail("start", "allowed: " + e.allowed());
    }
    own.transient = long(r.integer(step_transient_key()));
    p.x = read_axis(r, "x", quantity::angle, {-std::numbers::pi, std::numbers::pi, render::axis_scale::linear, render::tick_kind::pi, "<i>φ</i>"});
    p.y = read_axis(r, "y", quantity::angular_velocity, default_y(m));
}

// The motion (its phase point) and its stroboscope up to the video's last time: for each step,
// its points from its transient on, kept as one polyline a step (phi wrapped).
void plan(const scene& sc, const std::vector<double>& times, panel_plan& pp, const stroboscope_trace_options& own,
          std::vector<sim::motion>& motions) {
    add_motions(sc, times, pp, own.motions, motions);
    const long last = long(std::floor(times.back() * pp.m.omega_drive / two_pi));
    const auto pts = sim::stepped_stroboscope(pp.m, sc.drive_steps, {own.motions[0][0], own.motions[0][1]}, last, stepped_drive_tol);
    pp.step_points.assign(sc.drive_steps.size() + 1, {});
    for (long n = 0; n <= last; ++n) {
        const std::size_t k = sim::step_in_period(sc.drive_steps, n);
        if (n >= first_shown_period(sc, own.transient, k))
            pp.step_points[k].push_back({sim::wrap_angle(pts[std::size_t(n)][0]), pts[std::size_t(n)][1]});
    }
}

void draw_frame(const frame_view& f, const panel_plan& pp, const stroboscope_trace_options& own, render::panel& out) {
    const panel_spec& p = *pp.spec;
    const render::style& st = f.sc.style;
    out.x = detail::drawn_axis(p.x);
    out.y = detail::drawn_axis(p.y);
    // The drive period the frame is in: a point at t_n shows from the frame at t_n on.
    const long now = sim::drive_period_at(pp.m, f.times[std::size_t(f.k)]);
    const std::size_t step = sim::step_in_period(f.sc.drive_steps, now);
    const long first = first_shown_period(f.sc, own.transient, step);
    // The state now, under the points: the stroboscope samples it once a drive period, so on a
    // periodic orbit it passes through each point as the point appears.
    const sim::state4 x = f.xs(pp.first_motion, f.k);
    render::line_layer pt;
    pt.line = false;
    pt.marker = render::marker_kind::circle;
    pt.marker_size_pt = 3.4 * st.line_width_pt;
    pt.s.c = with_alpha(st.palette[(pp.colours[0] + 1) % st.palette.size()], 0.85);
    pt.lines.push_back({{sim::wrap_angle(x[0]), x[1]}});
    out.layers.emplace_back(std::move(pt));
    if (now >= first && step < pp.step_points.size()) {
        const auto& all = pp.step_points[step];
        const std::size_t n = std::min(all.size(), std::size_t(now - first + 1));
        render::line_layer pts;
        pts.line = false;
        pts.marker = render::marker_kind::circle;
        pts.marker_size_pt = 4.2 * st.line_width_pt;
        pts.s.c = st.highlight;
        pts.lines.push_back(render::polyline(all.begin(), all.begin() + long(n)));
        out.layers.emplace_back(std::move(pts));
    }
    mark_moving(out, 0);  // the state and the points grow with the video
}

double steps(const scene& sc, const panel_spec&, const stroboscope_trace_options&) {
    // The motion twice (at the frames, at the stroboscope's times) over the video's simulation time.
    const double seconds = sim_time(sc.video.clock, double(sc.video.frames) * sc.video.fps_den / sc.video.fps_num);
    return trajectory_steps(sc.model.omega(), 0.0, 2.0, seconds, stepped_drive_tol);
}
}  // namespace

long first_shown_period(const scene& sc, long transient, std::size_t step) {
    return (step == 0 ? 0 : sc.drive_steps[step - 1].period) + transient;
}

const panel_unit& stroboscope_trace_unit() {
    static const panel_unit u = make_unit(kind<stroboscope_trace_options>{
        .animated = true,
        .axes = true,
        .driven = true,
        .decl = {"stroboscope-trace",
                 "Animation: the driven pendulum's stroboscopic points (φ wrapped to [−π, π), φ̇) appearing at t = 2πn/Ω as the video "
                 "passes them, after a transient, over its moving phase point; with [model] drive_steps, the points of "
                 "the step in force, after that step's transient.",
                 {axis_key("x", "angle φ", "rad", "range [-π, π], π ticks, label φ"), y_phase_key(), start_key(), step_transient_key()},
                 "[video]\nsize = [320, 240]\nduration = \"2s\"\nspeed = 200\n\n"
                 "[model]\nkind = \"driven\"\nl = 9.8\nc = 0.5\ndrive = 1.5\nomega_drive = 0.6666666666666666\n"
                 "drive_steps = [[20, 1.45]]\n\n"
                 "[[panel]]\nkind = \"stroboscope-trace\"\nstart = [0, 0]\ntransient = 5\n"
                 "x = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>φ</i>\" }\n"
                 "y = { range = [-1, 3], label = \"<i>φ̇</i>\" }\n",
                 "../tests/references/09-route-to-chaos.frame-000270.png"},
        .parse = parse, .steps = steps, .pixels_per_radian = x_axis_pixels_per_radian, .plan = plan, .draw_frame = draw_frame});
    return u;
}

}  // namespace kyvadlo::scene::panels
