#include "scene/panels/animation_panel.hpp"

#include "render/ticks.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/trail_samples.hpp"
#include "sim/drive_steps.hpp"
#include "sim/models.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

render::color with_alpha(render::color c, double a) {
    c.a = a;
    return c;
}

double trail_width(const frame_view& f, const motion_options& own, double usual) {
    if (own.trail_width > 0) return own.trail_width;
    const double line = usual * f.sc.style.line_width_pt;
    return own.fan_count > 0 ? line : std::max(line, 0.0025 * f.sc.height_pt);
}

// Cairo's cost grows with the number of paths stroked, so a trail is `bins` paths, not a path a segment.
void add_trail(render::panel& out, const std::vector<render::point>& pts, render::color c, double width, const render::style& st, int bins) {
    const std::size_t n = pts.size();
    if (n < 2) return;
    // Its newest part (alpha 0.85) at least 3:1 against the background.
    c = render::with_contrast(c, st.background, 0.85, 3.0);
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

void add_motions(const scene& sc, const std::vector<double>& times, const panel_plan& pp, const std::vector<std::array<double, 4>>& starts,
                 std::vector<sim::motion>& motions) {
    if (!pp.m.is_driven()) return add_motions(pp, starts, motions);
    // Each driven motion's states at every frame time, computed once (16 bytes a frame), piece by
    // piece across the drive's steps, at the tolerance and by the integration that the
    // stroboscope-trace's points use: in chaos a looser one would part from them.
    for (const auto& m0 : starts) {
        const auto xs = std::make_shared<const std::vector<sim::state2>>(
            sim::stepped_drive_states(pp.m, sc.drive_steps, {m0[0], m0[1]}, times, stepped_drive_tol));
        sim::motion mo{pp.m, {m0[0], m0[1], 0, 0}, {}};
        mo.at_frame = [xs](long long k) {
            const auto& x = (*xs)[std::size_t(k)];
            return sim::state4{x[0], x[1], 0, 0};
        };
        motions.push_back(std::move(mo));
    }
}

bool always(const panel_spec&, const panel_options&) { return true; }

render::point bob1(const sim::model& m, const sim::state4& x) {
    const double l = m.is_double() ? m.l1 : m.l;
    return {l * std::sin(x[0]), -l * std::cos(x[0])};
}
render::point bob2(const sim::model& m, const sim::state4& x) {
    const render::point b = bob1(m, x);
    return {b.x + m.l2 * std::sin(x[2]), b.y - m.l2 * std::cos(x[2])};
}

std::array<render::color, 2> bob_colors(const panel_spec& p, bool two, const render::style& st, std::size_t index, std::size_t count,
                                       std::size_t colour) {
    const auto& own = p.options<motion_options>();
    if (own.fan_count > 0) {
        const render::color c = render::sample(st.map, double(index) / double(std::max<std::size_t>(1, count - 1)));
        return {c, c};
    }
    if (!own.bob_colors.empty()) {
        const auto& bc = own.bob_colors;
        return two ? std::array{bc[(2 * index) % bc.size()], bc[(2 * index + 1) % bc.size()]}
                   : std::array{bc[index % bc.size()], bc[index % bc.size()]};
    }
    const auto& pal = st.palette;
    // A double pendulum takes two colours a motion, so that the next motion's do not repeat them.
    return two ? std::array{pal[(2 * colour + 2) % pal.size()], pal[(2 * colour + 1) % pal.size()]}
               : std::array{pal[(colour + 1) % pal.size()], pal[(colour + 1) % pal.size()]};
}

namespace {

double bob_size_pt(const panel_plan& pp) { return 0.075 * std::min(pp.area_w_pt, pp.area_h_pt); }

}  // namespace

bool has_overlay(const panel_plan& pp) {
    return pp.motion_count > 0 && pp.spec->options<motion_options>().fan_count == 0 && (pp.show_parameters || pp.show_energy);
}

std::vector<std::string> overlay_lines(const panel_plan& pp, double e, std::optional<double> drive) {
    const sim::model& m = pp.m;
    const bool cs = pp.lang == "cs";
    // Whose energy: the linear and the nonlinear model give one start different energies.
    const char* model = nullptr;
    switch (m.kind) {
    case sim::model_kind::linear: model = cs ? "lineární" : "linear"; break;
    case sim::model_kind::linear_damped: model = cs ? "lineární, tlumené" : "linear, damped"; break;
    case sim::model_kind::simple: model = cs ? "nelineární" : "nonlinear"; break;
    case sim::model_kind::damped: model = cs ? "tlumené" : "damped"; break;
    case sim::model_kind::driven: model = cs ? "buzené" : "driven"; break;
    case sim::model_kind::linear_driven: model = cs ? "lineární, buzené" : "linear, driven"; break;
    default: model = cs ? "dvojité" : "double"; break;
    }
    std::vector<std::string> out;
    // The damping only where the model has one: "c = 0 1/s" on an undamped swing says nothing.
    const bool damped = m.kind == sim::model_kind::damped || m.kind == sim::model_kind::linear_damped;
    if (pp.show_parameters)
        out.push_back(m.is_double() ? fmt::format("<i>m</i><sub>1</sub> = {:g} kg, <i>m</i><sub>2</sub> = {:g} kg, <i>l</i><sub>1</sub> = {:g} m, "
                                                  "<i>l</i><sub>2</sub> = {:g} m",
                                                  m.m1, m.m2, m.l1, m.l2)
                      // The drive's: what a driven pendulum's teacher turns and reads (ω = √(g/l) with the axes).
                      : m.is_driven() ? fmt::format("<i>c</i> = {:g} 1/s, <i>A</i> = {:g} 1/s², <i>Ω</i> = {:.4g} rad/s", m.c,
                                                    drive.value_or(m.drive), m.omega_drive)
                      : damped ? fmt::format("<i>l</i> = {:g} m, <i>g</i> = {:g} m/s², <i>c</i> = {:g} 1/s", m.l, m.g, m.c)
                               : fmt::format("<i>l</i> = {:g} m, <i>g</i> = {:g} m/s²", m.l, m.g));
    if (pp.show_energy) {
        const std::string energy = m.is_double() ? fmt::format("<i>E</i> = {:.4g} J", e) : fmt::format("<i>H</i> = {:.4g} 1/s²", e);
        if (pp.model_apart) {
            out.push_back(energy);
            out.push_back(fmt::format("({})", model));
        } else {
            out.push_back(fmt::format("{} ({})", energy, model));
        }
    }
    return out;
}

// One scale for the whole video: the box the motion reaches, with room for the bobs, fills the
// area and is centred in it. The overlay goes beside the motion, in the lower left corner, where
// the area is wider than the motion needs; else in a strip below it, whichever leaves the
// motion larger.
rig_fit fit_rig(const panel_plan& pp) {
    const double w = std::max(1.0, pp.area_w_pt), h = std::max(1.0, pp.area_h_pt);
    const double pad = 0.6 * bob_size_pt(pp) + 0.02 * std::min(w, h);
    double x0 = pp.box[0], x1 = pp.box[1], y0 = pp.box[2], y1 = pp.box[3];
    // A motion at rest (or nearly) still gets a frame of a fifth of its reach.
    const double least = 0.2 * pp.reach;
    if (x1 - x0 < least) x0 = 0.5 * (x0 + x1) - 0.5 * least, x1 = x0 + least;
    if (y1 - y0 < least) y0 = 0.5 * (y0 + y1) - 0.5 * least, y1 = y0 + least;
    const auto scale = [&](double room_w, double room_h) {
        return std::max(1e-9, std::min((room_w - 2 * pad) / (x1 - x0), (room_h - 2 * pad) / (y1 - y0)));
    };
    rig_fit fit;
    double s = scale(w, h);
    // An overlay that would leave the motion less than half its size (text too large for the
    // panel) is left out.
    if (has_overlay(pp)) {
        const int lines = int(pp.show_parameters) + int(pp.show_energy) * (pp.model_apart ? 2 : 1);
        const double strip = (0.2 + 1.2 * lines) * pp.overlay_pt, beside = pp.overlay_w_pt + 0.6 * pp.overlay_pt;
        const double below = scale(w, h - strip), aside = scale(w - 2 * beside, h);
        if (std::max(aside, below) >= 0.5 * s) {
            fit.overlay = true;
            if (aside >= below) s = aside, fit.overlay_beside = true;
            else s = below, fit.strip_pt = strip;
        }
    }
    fit.pt_per_m = s;
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1), hm = h - fit.strip_pt;
    fit.lo = {cx - 0.5 * w / s, cy - 0.5 * hm / s - fit.strip_pt / s};
    fit.hi = {cx + 0.5 * w / s, cy + 0.5 * hm / s};
    return fit;
}

void draw_pendulums(const frame_view& f, const panel_plan& pp, const motion_options& own, render::panel& out) {
    const panel_spec& p = *pp.spec;
    const render::style& st = f.sc.style;
    const auto& xs = f.xs;
    const long long k = f.k;
    const rig_fit fit = fit_rig(pp);
    out.x = {fit.lo.x, fit.hi.x, render::axis_scale::linear, render::tick_kind::automatic, ""};
    out.y = {fit.lo.y, fit.hi.y, render::axis_scale::linear, render::tick_kind::automatic, ""};
    out.equal_aspect = true;
    out.frame = false;
    if (f.fixed) {
        render::line_layer vertical;
        vertical.lines.push_back({{0, 0}, {0, std::max(-pp.reach, pp.box[2])}});
        vertical.s.c = st.grid_color;
        vertical.s.dash_pt = std::vector<double>{4, 4};
        vertical.s.width_pt = st.axis_width_pt;
        out.layers.emplace_back(std::move(vertical));
    }
    const std::size_t still = out.layers.size();
    const double bob_pt = bob_size_pt(pp);
    const double px = fit.pt_per_m * f.sc.video.height / f.sc.height_pt;
    const render::point px_per_m{px, px};
    const bool fan = own.fan_count > 0, two = pp.m.is_double();
    const auto rates = [&](const sim::state4& x) { return angle_rates(pp.m, x); };
    for (std::size_t m = 0; m < pp.motion_count; ++m) {
        const std::size_t id = pp.first_motion + m;
        const auto colors = bob_colors(p, two, st, m, pp.motion_count, fan ? 0 : pp.colours[m]);
        const double trail_w = trail_width(f, own, fan ? 0.5 : 1.2);
        // A fan's trails are many and half a line wide: alpha steps of 0.11 show no more on them
        // than steps of 0.05, and the frame strokes half as many paths.
        const int bins = fan ? fan_trail_bins : trail_bins;
        if (two && !fan)
            add_trail(out, trail_points(xs, id, f.first, k, f.times, rates, [&](const sim::state4& x) { return bob1(pp.m, x); }, px_per_m),
                      colors[0], trail_w, st, bins);
        add_trail(out, trail_points(xs, id, f.first, k, f.times, rates,
                                    [&](const sim::state4& x) { return two ? bob2(pp.m, x) : bob1(pp.m, x); }, px_per_m),
                  colors[1], trail_w, st, bins);
        const auto& x = xs(id, k);
        render::line_layer rod;
        rod.lines.push_back(two ? render::polyline{{0, 0}, bob1(pp.m, x), bob2(pp.m, x)} : render::polyline{{0, 0}, bob1(pp.m, x)});
        rod.s.c = fan ? with_alpha(colors[1], 0.5) : st.foreground;
        rod.s.width_pt = (fan ? 0.8 : 2.2) * st.line_width_pt;
        rod.s.dash_pt = std::vector<double>{};
        out.layers.emplace_back(std::move(rod));
        // One layer a bob colour: the upper bob, then the lower (or only) one; one layer for both
        // when they are alike (a fan's).
        const bool alike = !two || (colors[0].r == colors[1].r && colors[0].g == colors[1].g && colors[0].b == colors[1].b && colors[0].a == colors[1].a);
        for (int b = alike ? 1 : 0; b < 2; ++b) {
            render::line_layer bobs;
            bobs.line = false;
            bobs.marker = render::marker_kind::circle;
            bobs.marker_size_pt = fan ? 0.35 * bob_pt : bob_pt;
            bobs.s.c = colors[std::size_t(b)];
            if (b == 0 || !two) bobs.lines.push_back({bob1(pp.m, x)});
            else bobs.lines.push_back(alike ? render::polyline{bob1(pp.m, x), bob2(pp.m, x)} : render::polyline{bob2(pp.m, x)});
            out.layers.emplace_back(std::move(bobs));
        }
    }
    // Overlay, in the strip below the motion: the model's parameters and the first motion's energy.
    if (fit.overlay) {
        // A drive turned in steps: the amplitude of the frame's drive period.
        const auto drive = pp.m.is_driven()
                               ? std::optional<double>(sim::drive_in_period(pp.m, f.sc.drive_steps, sim::drive_period_at(pp.m, f.times[std::size_t(k)])))
                               : std::nullopt;
        const auto lines = overlay_lines(pp, sim::energy(pp.m, xs(pp.first_motion, k)), drive);
        // One layer a line, so that each starts at the left; the last at the bottom.
        const double pad = 0.3 * pp.overlay_pt / fit.pt_per_m, step = 1.2 * pp.overlay_pt / fit.pt_per_m;
        double y = fit.lo.y + pad;
        for (auto line = lines.rbegin(); line != lines.rend(); ++line) {
            render::text_layer info;
            info.at = {fit.lo.x + pad, y};
            info.anchor_x = 0;
            info.anchor_y = 1;
            info.markup = render::figure_number(*line, render::decimal_of(st));
            info.size_pt = pp.overlay_pt;
            out.layers.emplace_back(std::move(info));
            y += step;
        }
    }
    render::line_layer pivot;
    pivot.line = false;
    pivot.marker = render::marker_kind::square;
    pivot.marker_size_pt = 0.4 * bob_pt;
    pivot.s.c = st.foreground;
    pivot.lines.push_back({{0, 0}});
    out.layers.emplace_back(std::move(pivot));
    mark_moving(out, still);
}

}  // namespace kyvadlo::scene::panels
