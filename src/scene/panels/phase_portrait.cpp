#include "scene/panels/phase_portrait.hpp"

#include "render/contour.hpp"
#include "scene/build_figure.hpp"
#include "scene/limits.hpp"
#include "scene/panels/annotations.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/curve_style.hpp"
#include "sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
const key_decl curves_key = choice_key("curves", "levels", {"levels", "trajectories"}, "what the curves are");
const key_decl level_count_key =
    integer_key("level_count", 12, 1, 500, "without levels: this many levels evenly spaced over the range of H in the plot");
const key_decl duration_key = number_key("duration", "time", quantity::time, 10.0, 1e-6, 1e6,
                                         "each trajectory's length; a closed orbit (undamped libration) at most one period");
const key_decl separatrix_key = with_allowed(boolean_key("separatrix", false, "the separatrix H = ω² highlighted"), "simple model only");
const key_decl arrows_key = integer_key("arrows", 0, 0, 20, "arrows a curve showing the direction of motion");
const key_decl field_key = choice_key("field", "none", {"none", "quiver", "streamlines"}, "the vector field (φ̇, v̇) drawn under the curves");
const key_decl heatmap_key = boolean_key("heatmap", false, "the energy as a heat map with a colour bar");
const key_decl level_labels_key =
    with_allowed(boolean_key("level_labels", false, "each level's value written on its curve"), "needs curves = \"levels\"");

key_decl trajectory_key() {
    key_decl k{"trajectory", "array of tables", "", "none", "[[panel.trajectory]] tables; with curves = \"trajectories\"",
               "a trajectory each, after those of starts, with its own look and legend entry"};
    k.keys = {{"start", "[φ0, v0]", "rad, rad/s", "required", "", "where the trajectory starts"},
              number_key("duration", "time", quantity::time, "the panel's duration", 1e-6, 1e6,
                         "the trajectory's length; a closed orbit at most one period")};
    for (auto& c : curve_style_keys()) k.keys.push_back(std::move(c));
    return k;
}

std::array<double, 2> read_start(const table_reader& r, const toml::node& e, std::string_view key) {
    const auto* pair = e.as_array();
    if (!pair || pair->size() != 2) r.fail_at(e, key, "expected [phi0, dphi0], e.g. [\"30deg\", 0]");
    return {r.quantity_of(*pair->get(0), key, quantity::angle), r.quantity_of(*pair->get(1), key, quantity::angular_velocity)};
}

// `starts` (the style's look by index) and then each [[panel.trajectory]] with its own.
void read_trajectories(const table_reader& r, panel_spec& p, phase_portrait_options& own) {
    if (const auto* n = r.node("starts")) {
        const auto* arr = n->as_array();
        if (!arr) r.fail("starts", "expected an array of [phi0, dphi0] pairs");
        for (const auto& e : *arr) {
            own.starts.push_back(read_start(r, e, "starts"));
            own.durations.push_back(own.duration);
            p.curve_styles.emplace_back();
        }
    }
    if (const auto* n = r.node("trajectory")) {
        const auto* arr = n->as_array();
        if (!arr || !arr->is_array_of_tables()) r.fail("trajectory", "expected [[panel.trajectory]] tables");
        if (!own.trajectories) r.fail("trajectory", "[[panel.trajectory]] needs curves = \"trajectories\"");
        static const auto keys = key_names(trajectory_key().keys);
        std::size_t index = 0;
        for (const auto& e : *arr) {
            const table_reader t = r.element("trajectory", *e.as_table(), ++index, keys);
            const auto* s = t.node("start");
            if (!s) t.fail("start", "a trajectory needs start = [phi0, dphi0]");
            own.starts.push_back(read_start(t, *s, "start"));
            if (const auto* a = s->as_array(); a && !a->empty()) warn_bare_turns(t, *a->get(0), "start", p.warnings);
            static const key_decl trajectory_duration = *find_key(trajectory_key().keys, "duration");
            own.durations.push_back(t.quantity(trajectory_duration, own.duration));
            p.curve_styles.push_back(read_curve_style(t));
        }
    }
}

// A closed orbit (an undamped libration) is drawn once around: more laps add nothing but
// dashes drawn over dashes. Its period comes from its energy; other motions keep `duration`.
double drawn_duration(const sim::model& m, const std::array<double, 2>& st, double duration) {
    const double w2 = m.g / m.l;
    if (m.c > 0 || m.kind == sim::model_kind::double_pendulum) return duration;
    if (m.kind == sim::model_kind::linear || m.kind == sim::model_kind::linear_damped) {
        if (st[0] == 0 && st[1] == 0) return duration;
        return std::min(duration, 2 * std::numbers::pi / std::sqrt(w2));
    }
    const double h = 0.5 * st[1] * st[1] - w2 * std::cos(st[0]);
    if (!(h < w2) || !(h > -w2)) return duration;  // a rotation, the separatrix, or at rest at the bottom
    return std::min(duration, sim::period_exact(std::acos(-h / w2), m.l, m.g));
}

void parse(const table_reader& r, panel_spec& p, phase_portrait_options& own, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angular_velocity, p.y);
    own.trajectories = r.choice(curves_key) == "trajectories";
    own.levels = r.quantities("levels", quantity::plain);
    own.level_count = int(r.integer(level_count_key));
    if (own.levels.size() > 500) r.fail("levels", fmt::format("{} levels; at most 500", own.levels.size()));
    own.duration = r.quantity(duration_key);
    read_trajectories(r, p, own);
    warn_starts_off_axes(r, p);
    if (own.starts.size() > 1000) r.fail("starts", fmt::format("{} trajectories; at most 1000", own.starts.size()));
    if (own.trajectories && own.starts.empty())
        r.fail("starts", "curves = \"trajectories\" needs starts = [[phi0, dphi0], ...] or [[panel.trajectory]] tables");
    own.separatrix = r.boolean(separatrix_key);
    if (own.separatrix && m.kind != sim::model_kind::simple) r.fail("separatrix", "the separatrix exists for the simple model only");
    own.arrows = int(r.integer(arrows_key));
    own.field = r.choice(field_key);
    own.heatmap = r.boolean(heatmap_key);
    own.heatmap_label = r.text("heatmap_label", "<i>H</i>");
    check_markup_at(r, "heatmap_label", own.heatmap_label);
    own.level_labels = r.boolean(level_labels_key);
    if (own.level_labels && own.trajectories) r.fail("level_labels", "level labels need curves = \"levels\"");
    if (m.is_double()) r.fail("kind", "a phase portrait needs a single-pendulum model");
}

void build(const scene& sc, const panel_spec& p, const phase_portrait_options& own, render::panel& out, render::figure&) {
    const sim::model& m = sc.model;
    const double w2 = m.g / m.l;
    if (own.heatmap) {
        // One cell per ~3 pt: smooth to the eye, compact in vector files.
        render::heatmap_layer h;
        h.grid = energy_grid(m, p, std::clamp(int(sc.width_pt * p.position[2] / 3), 20, 600),
                             std::clamp(int(sc.height_pt * p.position[3] / 3), 20, 600));
        const auto [lo, hi] = std::minmax_element(h.grid.values.begin(), h.grid.values.end());
        h.v_min = *lo;
        h.v_max = *hi;
        h.bar_label = own.heatmap_label;
        out.layers.emplace_back(std::move(h));
    }
    if (own.field == "quiver") {
        render::quiver_layer q;
        q.s = solid();
        q.s.c = sc.style.palette.size() > 1 ? sc.style.palette[1] : sc.style.foreground;
        q.s.width_pt = 0.6 * sc.style.line_width_pt;
        const auto f = vector_field(m);
        const int nx = 24, ny = 14;
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const render::point at{p.x.min + (p.x.max - p.x.min) * (i + 0.5) / nx, p.y.min + (p.y.max - p.y.min) * (j + 0.5) / ny};
                q.at.push_back(at);
                q.vec.push_back(f.at(at));
            }
        out.layers.emplace_back(std::move(q));
    } else if (own.field == "streamlines") {
        render::streamline_layer sl;
        sl.field = vector_field(m);
        sl.seeds_x = 12;
        sl.seeds_y = 7;
        sl.s = solid();
        sl.s.c = sc.style.palette.size() > 1 ? sc.style.palette[1] : sc.style.foreground;
        sl.s.width_pt = 0.6 * sc.style.line_width_pt;
        out.layers.emplace_back(std::move(sl));
    }
    if (own.trajectories) {
        const int n = std::max(400, 4 * detail::samples_for(sc, p));
        sim::integrate_options o;
        o.estimate_error = false;
        o.tol = 1e-9;
        const auto times = sim::sample_times(own.duration, std::size_t(n));
        // One layer a trajectory, so that each has its own look (series k) and legend entry.
        for (std::size_t k = 0; k < own.starts.size(); ++k) {
            render::line_layer l;
            l.s = stroke_of(p.curve_styles[k], int(k));
            l.legend = p.curve_styles[k].label;
            l.arrows_per_line = own.arrows;
            const double d = drawn_duration(m, own.starts[k], own.durations[k]);
            const auto tr = sim::simulate(m, {own.starts[k][0], own.starts[k][1]}, d == own.duration ? times : sim::sample_times(d, std::size_t(n)), o);
            render::polyline pl;
            for (const auto& x : tr.x) pl.push_back({x[0], x[1]});
            l.lines.push_back(std::move(pl));
            out.layers.emplace_back(std::move(l));
        }
    } else {
        // Level curves of the energy on a grid fine enough for the page (~1 pt per cell).
        render::contour_layer c;
        c.grid = energy_grid(m, p, std::clamp(int(sc.width_pt * p.position[2]), 60, 1200),
                             std::clamp(int(sc.height_pt * p.position[3]), 60, 1200));
        const auto [lo, hi] = std::minmax_element(c.grid.values.begin(), c.grid.values.end());
        c.levels = own.levels;
        if (c.levels.empty())
            for (int k = 0; k < own.level_count; ++k) c.levels.push_back(*lo + (*hi - *lo) * (k + 0.5) / own.level_count);
        // A level beside the highlighted separatrix would read as a doubled one.
        if (own.separatrix) {
            const double pt_x = sc.width_pt * p.position[2] / (p.x.max - p.x.min), pt_v = sc.height_pt * p.position[3] / (p.y.max - p.y.min);
            const double gap = separatrix_gap_pt(sc.style.line_width_pt, sc.style.highlight_width_pt);
            std::erase_if(c.levels, [&](double h) { return hugs_separatrix(h, std::sqrt(w2), pt_x, pt_v, gap); });
        }
        c.s = solid();
        c.arrows_per_curve = own.arrows;
        c.direction = vector_field(m);
        c.inline_labels = own.level_labels;
        c.lines = render::trace_levels(c.grid, c.levels);
        out.layers.emplace_back(std::move(c));
    }
    if (own.separatrix) {
        // H = w^2 exactly: v = +-2 w cos(phi/2), drawn from its closed form.
        const double w = std::sqrt(w2);
        render::line_layer sep;
        sep.s = highlight(sc);
        sep.lines = separatrix_curves(w, p.x.min, p.x.max, 4 * detail::samples_for(sc, p));
        out.layers.emplace_back(std::move(sep));
    }
}
double steps(const scene& sc, const panel_spec&, const phase_portrait_options& own) {
    if (!own.trajectories) return 0;
    double fastest = 0, longest = 0;
    for (const auto& s : own.starts) fastest = std::max(fastest, std::fabs(s[1]));
    for (double d : own.durations) longest = std::max(longest, d);
    return integration_work(sc, fastest, double(own.starts.size()), longest, 1e-10);
}
double curves(const panel_spec&, const phase_portrait_options& own) {
    return double(own.trajectories ? own.starts.size() : own.levels.empty() ? std::size_t(own.level_count) : own.levels.size());
}
}  // namespace

const panel_unit& phase_portrait_unit() {
    static const panel_unit u = make_unit(kind<phase_portrait_options>{
        .axes = true,
        .decl = {"phase-portrait",
         "The phase plane (φ, v) of a single-pendulum model (Figures 3.1, 3.2, 4.1): level curves of the energy, or trajectories "
         "from given starts.",
         {x_phase_key(), y_phase_key(),
          curves_key,
          {"levels", "array of numbers", "1/s²", "evenly spaced levels", "at most 500", "the energies H of the level curves"},
          level_count_key,
          {"starts", "array of [φ0, v0]", "rad, rad/s", "none", "at most 1000 with the trajectory tables; these or [[panel.trajectory]] with curves = \"trajectories\"",
           "the trajectories' starts, each in the style's next colour and dash"},
          duration_key,
          trajectory_key(),
          separatrix_key,
          arrows_key,
          field_key,
          heatmap_key,
          {"heatmap_label", "text", "", "H", "Pango markup", "the colour bar's label"},
          level_labels_key},
         "[[panel]]\nkind = \"phase-portrait\"\nx = { range = [\"-3pi\", \"3pi\"], ticks = \"pi\", label = \"<i>φ</i>\" }\n"
         "y = { range = [-8, 8], scale = \"linear\", label = \"<i>v</i>\" }\nlevels = [-9, -4.5, 1, 7.5, 14]\nseparatrix = true\narrows = 1\n",
         "../tests/references/fig-4-1.png"},
        .parse = parse, .build = build, .steps = steps, .pixels_per_radian = x_axis_pixels_per_radian, .curves = curves});
    return u;
}

}  // namespace kyvadlo::scene::panels
