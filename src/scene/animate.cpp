#include "scene/animate.hpp"

#include "core/staged_folder.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "render/contour.hpp"
#include "render/draw.hpp"
#include "render/surface.hpp"
#include "scene/motion_states.hpp"
#include "sim/exact_simple.hpp"
#include "sim/normal_modes.hpp"
#include "sim/period.hpp"
#include "sim/simulate.hpp"
#include "video/encoder.hpp"
#include "video/frame_queue.hpp"

#include <cairo.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <thread>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

int cores() { return int(std::max(1u, std::thread::hardware_concurrency())); }

// What a panel shows: which motions are its own, and the static curves.
struct panel_plan {
    const panel_spec* spec = nullptr;
    sim::model m;                                  // the panel's model
    std::size_t first_motion = 0, motion_count = 0;  // its motions in the animation's motion_states
    std::vector<render::polyline> static_curves;   // level curves (phase point)
    std::vector<render::polyline> separatrix;
    double reach = 1;                              // largest distance of a bob from the pivot, m
    std::string note;                              // shown under the panel's title (a mode's period)
};

render::color with_alpha(render::color c, double a) {
    c.a = a;
    return c;
}

std::vector<double> frame_times(const video_spec& vs) {
    std::vector<double> times(static_cast<std::size_t>(vs.frames));
    for (long long k = 0; k < vs.frames; ++k) times[std::size_t(k)] = double(k) * vs.fps_den / vs.fps_num;
    return times;
}

// An animation planned: its frame times, each panel's plan, and the states of every motion,
// computed as the frames ask for them.
struct animation {
    const scene& sc;
    std::vector<double> times;
    std::vector<panel_plan> plans;
    std::unique_ptr<motion_states> states;
    long long trail_frames = 0;  // the longest trail, frames

    // `lag`: how many frames rendering workers can be apart; `threads` integrate the motions.
    animation(const scene& s, long long lag, int threads);
};

animation::animation(const scene& s, long long lag, int threads) : sc(s), times(frame_times(s.video)) {
    std::vector<motion> motions;
    const double fps = double(sc.video.fps_num) / sc.video.fps_den;
    for (const auto& p : sc.panels) {
        panel_plan pp;
        pp.spec = &p;
        // Only trails that are drawn keep states alive: a cloud (one marker a point) and the
        // period trace draw none, and a 1 s trail kept for 20 000 cloud points would hold
        // 60 frames of all of them (66 MB at 60 fps).
        const bool trail_drawn = p.kind != panel_kind::period_trace && !(p.kind == panel_kind::phase_point && p.cloud_count > 0);
        if (trail_drawn) trail_frames = std::max(trail_frames, std::llround(p.trail * fps));
        pp.m = sc.model;
        if (p.model_kind) {
            pp.m.kind = *p.model_kind;
            if (!pp.m.is_damped()) pp.m.c = 0;
        }
        std::vector<std::array<double, 4>> starts = p.motions;
        if (p.kind == panel_kind::double_motion && starts.empty()) {
            // A normal mode at small amplitude: the start along its exact shape, from rest.
            const auto md = sim::normal_modes(pp.m);
            const auto& mode = p.mode == "anti-phase" ? md.anti_phase : md.in_phase;
            starts.push_back({p.phi, 0, p.phi * mode.shape, 0});
            pp.note = fmt::format("{} = {:.4f} s (<i>T</i><sub>{}</sub> Pook = {:.4f} s)", "<i>T</i>", mode.period,
                                  p.mode == "anti-phase" ? 2 : 1, p.mode == "anti-phase" ? md.t2_pook : md.t1_pook);
        }
        if (p.cloud_count > 0) {
            // A cloud of starts on a grid over the given rectangle, carried by the flow.
            const int side = int(std::ceil(std::sqrt(double(p.cloud_count))));
            for (int j = 0; j < side; ++j)
                for (int i = 0; i < side; ++i)
                    starts.push_back({p.cloud[0] + (p.cloud[1] - p.cloud[0]) * (i + 0.5) / side,
                                      p.cloud[2] + (p.cloud[3] - p.cloud[2]) * (j + 0.5) / side, 0, 0});
        }
        if (p.fan_count > 0) {
            starts.clear();
            for (int i = 0; i < p.fan_count; ++i) {
                auto s0 = p.motions.front();
                s0[0] += i * p.fan_spread;
                starts.push_back(s0);
            }
        }
        if (p.sweep[1] > 0 && p.kind == panel_kind::pendulum_motion) {
            // The amplitude sweeps over the video: at frame k the exact solution released from
            // rest at a_k, at time t_k (not one trajectory: a sequence of swings, one a frame).
            const double n = double(std::max<std::size_t>(1, times.size() - 1));
            const double w2 = pp.m.g / pp.m.l, a0 = p.sweep[0], a1 = p.sweep[1];
            const std::vector<double>* ts = &times;
            motion mo;
            mo.at_frame = [=](long long k) {
                const double a = a0 + (a1 - a0) * double(k) / n;
                const auto x = sim::simple_exact(w2, a, 0.0).at((*ts)[std::size_t(k)]);
                return sim::state4{x[0], x[1], 0, 0};
            };
            motions.push_back(std::move(mo));
        }
        for (const auto& m0 : starts) motions.push_back({pp.m, {m0[0], m0[1], m0[2], m0[3]}, {}});
        pp.first_motion = plans.empty() ? 0 : plans.back().first_motion + plans.back().motion_count;
        pp.motion_count = motions.size() - pp.first_motion;
        pp.reach = pp.m.is_double() ? pp.m.l1 + pp.m.l2 : pp.m.l;
        plans.push_back(std::move(pp));
    }
    // Only as accurate as a frame can show: a local tolerance of a thousandth of a pixel on the
    // finest panel (the global error of a regular motion stays well under a hundredth), never
    // looser than 1e-6 nor tighter than 1e-12. The double pendulum keeps 1e-10: its chaos
    // amplifies any error, and the tighter the start, the longer the picture stays true.
    sim::integrate_options o;
    o.estimate_error = false;
    const double ppr = pixels_per_radian(sc);
    o.tol = sc.model.is_double() || ppr <= 0 ? 1e-10 : std::clamp(1e-3 / ppr, 1e-12, 1e-6);
    states = std::make_unique<motion_states>(std::move(motions), times, o, trail_frames + lag, threads);
    // What does not move, while the states' thread prepares the motions.
    for (auto& pp : plans) {
        const panel_spec& p = *pp.spec;
        if (p.kind == panel_kind::phase_point) {
            // The level curve of each motion's start (its whole orbit when undamped).
            render::grid2d g{p.x.min, p.x.max, p.y.min, p.y.max, 500, 300, {}};
            for (int j = 0; j < g.ny; ++j)
                for (int i = 0; i < g.nx; ++i)
                    g.values.push_back(sim::energy(pp.m, {g.x0 + (g.x1 - g.x0) * i / (g.nx - 1), g.y0 + (g.y1 - g.y0) * j / (g.ny - 1), 0, 0}));
            if (p.cloud_count > 0) {
                const auto [lo, hi] = std::minmax_element(g.values.begin(), g.values.end());
                for (int k = 1; k <= 12; ++k)
                    for (auto& c : render::contour_lines(g, *lo + (*hi - *lo) * k / 13.0)) pp.static_curves.push_back(std::move(c));
            } else if (!pp.m.is_damped() || pp.m.c == 0)
                for (const auto& m0 : p.motions)
                    for (auto& c : render::contour_lines(g, sim::energy(pp.m, {m0[0], m0[1], 0, 0}))) pp.static_curves.push_back(std::move(c));
            if (p.separatrix && pp.m.kind == sim::model_kind::simple) {
                const double w = pp.m.omega();
                for (double sign : {1.0, -1.0}) {
                    render::polyline pl;
                    for (int i = 0; i <= 800; ++i) {
                        const double phi = p.x.min + (p.x.max - p.x.min) * i / 800;
                        pl.push_back({phi, sign * 2 * w * std::fabs(std::cos(0.5 * phi))});
                    }
                    pp.separatrix.push_back(std::move(pl));
                }
            }
        }
    }
}

// Bob positions in the panel's data coordinates (y up): simple, or upper and lower bob.
render::point bob1(const sim::model& m, const sim::state4& x) {
    const double l = m.is_double() ? m.l1 : m.l;
    return {l * std::sin(x[0]), -l * std::cos(x[0])};
}
render::point bob2(const sim::model& m, const sim::state4& x) {
    const render::point b = bob1(m, x);
    return {b.x + m.l2 * std::sin(x[2]), b.y - m.l2 * std::cos(x[2])};
}

// A fading trail: the last `n` positions split into alpha bins, one path per bin rather than
// per segment, since Cairo's cost grows with the number of paths stroked.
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

// Which of a frame's layers to describe: all of them; the moving ones alone (a worker draws the
// rest from the cached background); or all for the fixed ones' sake (the background's), the
// moving ones from the motions' starts instead of their states, which need not be computed yet.
enum class frame_part { whole, moving, fixed };

// Frame k described. Each panel's layers that stay the same in every frame come first
// (panel::fixed_layers).
render::figure frame(const animation& an, long long k, frame_part part = frame_part::whole) {
    const scene& sc = an.sc;
    const auto& times = an.times;
    const bool fixed = part != frame_part::moving;
    const motion_states::window xs = part == frame_part::fixed && k == 0 ? an.states->starts()
                                                                         : an.states->get(std::max(0LL, k - an.trail_frames), k);
    render::figure fig;
    fig.width_pt = sc.width_pt;
    fig.height_pt = sc.height_pt;
    const double fps = double(sc.video.fps_num) / sc.video.fps_den;
    const render::style& st = sc.style;
    for (const auto& pp : an.plans) {
        const panel_spec& p = *pp.spec;
        render::panel out;
        out.left = p.position[0];
        out.top = p.position[1];
        out.width = p.position[2];
        out.height = p.position[3];
        out.title = pp.note.empty() ? p.title : p.title + "\n" + pp.note;
        const long long trail_frames = std::llround(p.trail * fps);
        const long long first = std::max(0LL, k - trail_frames);
        if (p.kind == panel_kind::period_trace) {
            // T/T0 and the approximations up to the current amplitude, with a marker on each.
            out.x = {p.x.min, p.x.max, p.x.scale, render::tick_kind::degrees, p.x.label};
            out.y = {p.y.min, p.y.max, p.y.scale, p.y.ticks, p.y.label};
            out.legend = p.legend;
            out.fixed_layers = 0;
            const double n = double(std::max<std::size_t>(1, times.size() - 1));
            const double a_now = p.sweep[0] + (p.sweep[1] - p.sweep[0]) * double(k) / n;
            auto trace = [&](auto ratio, int series, const std::string& legend) {
                render::line_layer l;
                l.s.series = series;
                l.legend = legend;
                render::polyline pl;
                for (int i = 0; i <= 400; ++i) {
                    const double a = p.sweep[0] + (a_now - p.sweep[0]) * i / 400.0;
                    pl.push_back({a, ratio(a)});
                }
                l.lines.push_back(std::move(pl));
                out.layers.emplace_back(std::move(l));
                render::line_layer dot;
                dot.line = false;
                dot.marker = render::marker_kind::circle;
                dot.marker_size_pt = 4 * st.line_width_pt;
                dot.s.series = series;
                dot.lines.push_back({{a_now, ratio(a_now)}});
                out.layers.emplace_back(std::move(dot));
            };
            trace([](double a) { return sim::period_ratio_exact(a); }, 0, "<i>T</i>/<i>T</i><sub>0</sub>");
            int series = 1;
            for (const auto& name : p.approximations)
                for (const auto& ap : sim::period_approximations())
                    if (ap.name == name) trace(ap.ratio, series++, std::string(ap.label));
        } else if (p.kind == panel_kind::phase_point) {
            out.x = {p.x.min, p.x.max, p.x.scale, p.x.ticks, p.x.label};
            out.y = {p.y.min, p.y.max, p.y.scale, p.y.ticks, p.y.label};
            if (fixed) {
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
            out.fixed_layers = out.layers.size();
            if (p.cloud_count > 0) {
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
            for (std::size_t m = 0; m < pp.motion_count && p.cloud_count == 0; ++m) {
                const std::size_t id = pp.first_motion + m;
                std::vector<render::point> trail;
                for (long long i = first; i <= k; ++i) trail.push_back({xs(id, i)[0], xs(id, i)[1]});
                const render::color c = st.palette[(m + 1) % st.palette.size()];
                add_trail(out, trail, c, 1.6 * st.line_width_pt);
                render::line_layer pt;
                pt.line = false;
                pt.marker = render::marker_kind::circle;
                pt.marker_size_pt = 4.5 * st.line_width_pt;
                pt.s.c = c;
                pt.lines.push_back({trail.back()});
                out.layers.emplace_back(std::move(pt));
            }
        } else {
            // The pendulum at a fixed scale, pivot in the middle, y up.
            const double r = 1.12 * pp.reach;
            out.x = {-r, r, render::axis_scale::linear, render::tick_kind::automatic, ""};
            out.y = {-r, r, render::axis_scale::linear, render::tick_kind::automatic, ""};
            out.equal_aspect = true;
            out.frame = false;
            if (fixed) {
                render::line_layer vertical;
                vertical.lines.push_back({{0, 0}, {0, -pp.reach}});
                vertical.s.c = st.grid_color;
                vertical.s.dash_pt = std::vector<double>{4, 4};
                vertical.s.width_pt = st.axis_width_pt;
                out.layers.emplace_back(std::move(vertical));
            }
            out.fixed_layers = out.layers.size();
            const double bob_pt = 0.075 * std::min(sc.width_pt * p.position[2], sc.height_pt * p.position[3]);
            for (std::size_t m = 0; m < pp.motion_count; ++m) {
                const std::size_t id = pp.first_motion + m;
                const bool fan = p.fan_count > 0;
                const render::color c = fan ? render::sample(st.map, double(m) / double(pp.motion_count - 1))
                                            : st.palette[(m + 1) % st.palette.size()];
                const bool two = p.kind == panel_kind::double_motion;
                std::vector<render::point> t1, t2;
                for (long long i = first; i <= k; ++i) {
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
                info.markup = pp.m.is_double()
                                  ? fmt::format("<i>m</i><sub>1</sub> = {:g} kg, <i>m</i><sub>2</sub> = {:g} kg, <i>l</i><sub>1</sub> = {:g} m, <i>l</i><sub>2</sub> = {:g} m\n<i>E</i> = {:.4f} J",
                                                pp.m.m1, pp.m.m2, pp.m.l1, pp.m.l2, e)
                                  : fmt::format("<i>l</i> = {:g} m, <i>g</i> = {:g} m/s², <i>c</i> = {:g} 1/s\n<i>H</i> = {:.4f} 1/s²", pp.m.l, pp.m.g, pp.m.c, e);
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
        fig.panels.push_back(std::move(out));
    }
    // The time, in the first panel's top left corner.
    if (!fig.panels.empty()) {
        auto& p0 = fig.panels.front();
        render::text_layer t;
        t.at = {p0.x.min + 0.03 * (p0.x.max - p0.x.min), p0.y.max - 0.03 * (p0.y.max - p0.y.min)};
        t.anchor_x = 0;
        t.anchor_y = 0;
        t.markup = fmt::format("<i>t</i> = {:.2f} s", times[std::size_t(k)]);
        p0.layers.emplace_back(std::move(t));
    }
    return fig;
}

// A worker's frame surface and what its last frame drew over the background.
struct canvas {
    cairo_surface_t* surface;
    std::vector<pixel_box> drawn;  // where it differs from the background
    bool fresh = true;             // never drawn: nothing of the background in it yet

    canvas(int width, int height) : surface(render::frame_surface(width, height)) {}
    ~canvas() { cairo_surface_destroy(surface); }
    canvas(const canvas&) = delete;
    canvas& operator=(const canvas&) = delete;
};

// What does not move, drawn once: the background of every frame and the layout that the
// moving parts are drawn in. Frame k is then the background with frame k's moving layers
// drawn over it: the same bytes as drawing the whole frame (tested), for much less work. Only
// the tiles the canvas's previous frame drew on are restored, and only the tiles frame k draws
// on (and those the reused yuv buffer's earlier frame drew on) are converted.
class fixed_background {
public:
    explicit fixed_background(const animation& an)
        : surface_(render::frame_surface(an.sc.video.width, an.sc.video.height)) {
        // Drawing throws when interrupted: the context and the surface are released on every path.
        std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> owned(surface_, cairo_surface_destroy);
        const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface_), cairo_destroy);
        layout_ = render::draw_fixed(cr.get(), frame(an, 0, frame_part::fixed), an.sc.style);
        const cairo_status_t st = cairo_status(cr.get());
        cairo_surface_flush(surface_);
        if (st != CAIRO_STATUS_SUCCESS) throw error(fmt::format("cairo: drawing the fixed background: {}", cairo_status_to_string(st)));
        owned.release();
    }
    ~fixed_background() { cairo_surface_destroy(surface_); }
    fixed_background(const fixed_background&) = delete;
    fixed_background& operator=(const fixed_background&) = delete;

    // Frame k onto the canvas (of the video's size); its `drawn` boxes become frame k's.
    void draw(canvas& c, const animation& an, long long k) const {
        const int w = an.sc.video.width, h = an.sc.video.height, stride = cairo_image_surface_get_stride(surface_);
        cairo_surface_flush(c.surface);
        const std::uint8_t* from = cairo_image_surface_get_data(surface_);
        std::uint8_t* to = cairo_image_surface_get_data(c.surface);
        if (c.fresh) {
            std::memcpy(to, from, std::size_t(stride) * std::size_t(h));
            cairo_surface_mark_dirty(c.surface);
        } else {
            for (const auto& b : c.drawn) {
                for (int j = b.y0; j < b.y1; ++j)
                    std::memcpy(to + std::size_t(j) * std::size_t(stride) + std::size_t(4 * b.x0),
                                from + std::size_t(j) * std::size_t(stride) + std::size_t(4 * b.x0), std::size_t(4 * (b.x1 - b.x0)));
                cairo_surface_mark_dirty_rectangle(c.surface, b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
            }
        }
        c.fresh = false;
        const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(c.surface), cairo_destroy);  // drawing may throw
        render::tile_damage tiles(w, h);
        render::draw_moving(cr.get(), frame(an, k, frame_part::moving), an.sc.style, layout_, &tiles);
        c.drawn = tiles.runs();
        const cairo_status_t st = cairo_status(cr.get());
        if (st != CAIRO_STATUS_SUCCESS) throw error(fmt::format("cairo: drawing frame {}: {}", k, cairo_status_to_string(st)));
        cairo_surface_flush(c.surface);
    }

    // The canvas's frame into `f`: whole when `f` is new, else only where its own earlier
    // frame or this one differ from the background.
    static void convert(const canvas& c, video::yuv_frame& f) {
        const int w = cairo_image_surface_get_width(c.surface), h = cairo_image_surface_get_height(c.surface);
        const std::uint8_t* data = cairo_image_surface_get_data(c.surface);
        const int stride = cairo_image_surface_get_stride(c.surface);
        if (f.width != w || f.height != h || f.y.size() != std::size_t(w) * std::size_t(h)) {
            video::bgra_to_yuv420(data, stride, w, h, f);
        } else {
            render::tile_damage tiles(w, h);
            for (const auto& b : f.painted) tiles.mark(b);
            for (const auto& b : c.drawn) tiles.mark(b);
            video::bgra_to_yuv420_boxes(data, stride, w, h, tiles.runs(), f);
        }
        f.painted = c.drawn;
    }

private:
    cairo_surface_t* surface_;
    render::figure_layout layout_;
};

void progress_line(long long done, long long total, double seconds) {
    const double fps = double(done) / std::max(1e-9, seconds);
    const int width = 30, filled = int(width * done / std::max(1LL, total));
    std::fprintf(stderr, "\r[%.*s%*s] %lld/%lld frames, %.0f fps, %.0f s left ", filled, "##############################",
                 width - filled, "", done, total, fps, double(total - done) / std::max(1e-9, fps));
    std::fflush(stderr);
}

}  // namespace

std::vector<video::yuv_frame> render_frames(const scene& sc, long long count) {
    const animation an(sc, 0, cores());
    const fixed_background background(an);
    std::vector<video::yuv_frame> out(std::size_t(std::min(count, sc.video.frames)));
    // Drawn as a pipeline's worker draws them: one canvas, and yuv buffers reused in turn (three
    // of them, so that a buffer comes back holding a frame other than the canvas's last).
    canvas c(sc.video.width, sc.video.height);
    std::array<video::yuv_frame, 3> buffers;
    for (std::size_t k = 0; k < out.size(); ++k) {
        background.draw(c, an, static_cast<long long>(k));
        auto& f = buffers[k % buffers.size()];
        fixed_background::convert(c, f);
        out[k] = f;
    }
    return out;
}

void compute_animation_states(const scene& sc) {
    const animation an(sc, 0, cores());
    for (long long k = 0; k < sc.video.frames; ++k) (void)an.states->get(k, k);
}

std::vector<std::string> render_animation_frames(const scene& sc, const std::vector<long long>& ks, double scale) {
    for (long long k : ks)
        if (k < 0 || k >= sc.video.frames) throw usage_error(fmt::format("frame {}: the animation has {} frames", k, sc.video.frames));
    const animation an(sc, 0, cores());
    // In order of frame (the states are computed forwards), each drawn in one go: the same
    // pixels as the cached background with the moving parts over it.
    std::vector<std::size_t> order(ks.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ks[a] < ks[b]; });
    std::vector<std::string> out(ks.size());
    for (std::size_t i : order) {
        const render::figure fig = frame(an, ks[i]);
        out[i] = render::render_to_bytes(render::format::png, {sc.width_pt, sc.height_pt, 72.0 * scale, sc.title},
                                         [&](cairo_t* cr) { render::draw_figure(cr, fig, sc.style); });
    }
    return out;
}

video::encoder_options encoder_settings(const scene& sc, const animate_request& req, std::string& format) {
    const auto& vs = sc.video;
    format = req.format.empty() ? vs.format : req.format;
    video::encoder_options eo;
    eo.width = vs.width;
    eo.height = vs.height;
    eo.fps_num = vs.fps_num;
    eo.fps_den = vs.fps_den;
    eo.crf = vs.crf;
    eo.preset = vs.preset;
    if (req.quality == "draft") {
        eo.crf = 28;
        eo.preset = "ultrafast";
    }
    if (req.lossless && format != "png") {  // a shard's intermediate: the merge decodes exactly these frames
        eo.crf = 0;
        eo.preset = "ultrafast";
        format = "mp4";
    }
    eo.format = format == "webm" ? video::container::webm : video::container::mp4;
    return eo;
}

animate_report render_animation(const scene& sc, const animate_request& req) {
    const auto t0 = clock_type::now();
    animate_report rep;
    const auto& vs = sc.video;
    if (vs.frames > 10'000'000) throw usage_error(fmt::format("{}: {} frames: allowed: at most 10^7", sc.file, vs.frames));
    const long long first = req.first_frame, end = req.end_frame < 0 ? vs.frames : req.end_frame;
    if (first < 0 || end > vs.frames || first >= end)
        throw usage_error(fmt::format("{}: frames {} to {}: the animation has frames 0 to {}", sc.file, first, end - 1, vs.frames - 1));
    const long long n = end - first;  // frames this render writes
    const int workers = req.workers > 0 ? req.workers : cores();  // at most
    // Frames the workers may finish ahead of the encoder: one for each worker running is enough
    // for the encoder never to wait on a worker that could have drawn ahead; more would only
    // hold more frames in memory. At most:
    const long long capacity = workers;
    // Frame times exactly k * den / num; the workers can be capacity + workers frames apart.
    const animation an(sc, capacity + workers, cores());
    const fixed_background background(an);

    std::string format;
    const video::encoder_options eo = encoder_settings(sc, req, format);
    fs::create_directories(req.out_dir);
    const bool png = format == "png";
    rep.path = (fs::path(req.out_dir) / (!req.file_name.empty() ? req.file_name : png ? sc.name : fmt::format("{}.{}", sc.name, format))).string();
    std::unique_ptr<video::encoder> enc;
    std::unique_ptr<staged_folder> frames;  // a PNG sequence appears whole or not at all
    if (png) frames = std::make_unique<staged_folder>(rep.path);
    else enc = std::make_unique<video::encoder>(rep.path, eo);

    const int first_workers = req.workers > 0 || png ? workers : 1;
    video::frame_queue queue(first_workers);
    std::atomic<long long> next{first};
    std::exception_ptr failure;
    std::mutex failure_m;
    auto fail = [&](std::exception_ptr e) {
        std::lock_guard lock(failure_m);
        if (!failure) failure = e;
        queue.cancel();
    };
    auto worker = [&] {
        try {
            canvas c(vs.width, vs.height);
            for (long long k = next++; k < end; k = next++) {
                throw_if_interrupted();
                background.draw(c, an, k);
                video::yuv_frame f = queue.spare();
                if (png)
                    frames->write(fmt::format("frame-{:06d}.png", k), render::encode_png(c.surface));
                else
                    fixed_background::convert(c, f);
                if (!queue.push(k - first, std::move(f))) break;
            }
        } catch (...) {
            fail(std::current_exception());
        }
    };
    // libx264 uses both cores of a small machine, and a frame often costs less to draw than to
    // encode: start with one worker (all of them when asked for a number, or for PNG frames)
    // and add one whenever the encoder spent more than a fifth of the last 30 frames waiting.
    // The output does not depend on how many there are.
    std::vector<std::thread> pool;
    for (int w = 0; w < first_workers; ++w) pool.emplace_back(worker);
    try {
        video::yuv_frame f;
        double waited = 0;
        auto interval = clock_type::now();
        for (long long k = 0; k < n; ++k) {
            throw_if_interrupted();
            const auto before = clock_type::now();
            if (!queue.pop(f)) break;
            waited += std::chrono::duration<double>(clock_type::now() - before).count();
            if (k == 0) {
                // The wait for the first frame is the states' and the worker's start, not a
                // worker too slow to keep up: counting it would add a worker (and its 8 MB
                // canvas at 1080p) to a render that one keeps up with.
                waited = 0;
                interval = clock_type::now();
            }
            if (k % 30 == 29) {
                const double span = std::chrono::duration<double>(clock_type::now() - interval).count();
                if (waited > 0.2 * span && int(pool.size()) < workers) {
                    pool.emplace_back(worker);
                    queue.set_capacity(static_cast<long long>(pool.size()));
                }
                waited = 0;
                interval = clock_type::now();
            }
            if (enc) enc->write(f);
            queue.recycle(std::move(f));
            if (req.progress && (k % 10 == 9 || k + 1 == n))
                progress_line(k + 1, n, std::chrono::duration<double>(clock_type::now() - t0).count());
        }
    } catch (...) {
        fail(std::current_exception());
    }
    for (auto& t : pool) t.join();
    if (req.progress) std::fprintf(stderr, "\n");
    if (failure) std::rethrow_exception(failure);  // the encoder's (or folder's) destructor removes the temporary output
    throw_if_interrupted();                         // a signal after the last frame still discards the output
    if (enc) {
        enc->finish();
        rep.bytes = enc->bytes_written();
    }
    if (frames) frames->commit();
    rep.frames = n;
    rep.workers = int(pool.size());
    rep.sim_seconds = an.states->seconds();
    rep.seconds = std::chrono::duration<double>(clock_type::now() - t0).count();
    return rep;
}

}  // namespace kyvadlo::scene
