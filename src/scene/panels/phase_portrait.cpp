#include "scene/panels/phase_portrait.hpp"

#include "scene/build_figure.hpp"
#include "scene/limits.hpp"
#include "scene/panels/common.hpp"
#include "sim/simulate.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angular_velocity, p.y);
    if (r.has("legend")) p.legend = read_legend(r);
    p.trajectories = r.choice("curves", "levels", {"levels", "trajectories"}) == "trajectories";
    p.levels = r.quantities("levels", quantity::plain);
    p.level_count = int(r.integer("level_count", 12, 1, 500));
    if (p.levels.size() > 500) r.fail("levels", fmt::format("{} levels; at most 500", p.levels.size()));
    if (const auto* n = r.node("starts")) {
        const auto* arr = n->as_array();
        if (!arr) r.fail("starts", "expected an array of [phi0, dphi0] pairs");
        for (const auto& e : *arr) {
            const auto* pair = e.as_array();
            if (!pair || pair->size() != 2) r.fail_at(e, "starts", "expected [phi0, dphi0], e.g. [\"30deg\", 0]");
            p.starts.push_back({r.quantity_of(*pair->get(0), "starts", quantity::angle),
                                r.quantity_of(*pair->get(1), "starts", quantity::angular_velocity)});
        }
    }
    warn_starts_off_axes(r, p);
    if (p.starts.size() > 1000) r.fail("starts", fmt::format("{} trajectories; at most 1000", p.starts.size()));
    if (p.trajectories && p.starts.empty()) r.fail("starts", "curves = \"trajectories\" needs starts = [[phi0, dphi0], ...]");
    p.duration = r.quantity("duration", quantity::time, 10.0, 1e-6, 1e6);
    p.separatrix = r.boolean("separatrix", false);
    if (p.separatrix && m.kind != sim::model_kind::simple) r.fail("separatrix", "the separatrix exists for the simple model only");
    p.arrows = int(r.integer("arrows", 0, 0, 20));
    p.field = r.choice("field", "none", {"none", "quiver", "streamlines"});
    p.heatmap = r.boolean("heatmap", false);
    p.heatmap_label = r.text("heatmap_label", "<i>H</i>");
    check_markup_at(r, "heatmap_label", p.heatmap_label);
    p.level_labels = r.boolean("level_labels", false);
    if (p.level_labels && p.trajectories) r.fail("level_labels", "level labels need curves = \"levels\"");
    if (m.is_double()) r.fail("kind", "a phase portrait needs a single-pendulum model");
}

void build(const scene& sc, const panel_spec& p, render::panel& out, render::figure&) {
    const sim::model& m = sc.model;
    const double w2 = m.g / m.l;
    if (p.heatmap) {
        // One cell per ~3 pt: smooth to the eye, compact in vector files.
        render::heatmap_layer h;
        h.grid = energy_grid(m, p, std::clamp(int(sc.width_pt * p.position[2] / 3), 20, 600),
                             std::clamp(int(sc.height_pt * p.position[3] / 3), 20, 600));
        const auto [lo, hi] = std::minmax_element(h.grid.values.begin(), h.grid.values.end());
        h.v_min = *lo;
        h.v_max = *hi;
        h.bar_label = p.heatmap_label;
        out.layers.emplace_back(std::move(h));
    }
    if (p.field == "quiver") {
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
                q.vec.push_back(f(at));
            }
        out.layers.emplace_back(std::move(q));
    } else if (p.field == "streamlines") {
        render::streamline_layer sl;
        sl.field = vector_field(m);
        sl.seeds_x = 12;
        sl.seeds_y = 7;
        sl.s = solid();
        sl.s.c = sc.style.palette.size() > 1 ? sc.style.palette[1] : sc.style.foreground;
        sl.s.width_pt = 0.6 * sc.style.line_width_pt;
        out.layers.emplace_back(std::move(sl));
    }
    if (p.trajectories) {
        const int n = std::max(400, 4 * detail::samples_for(sc, p));
        sim::integrate_options o;
        o.estimate_error = false;
        o.tol = 1e-9;
        const auto times = sim::sample_times(p.duration, std::size_t(n));
        render::line_layer l;
        l.s = solid();
        l.arrows_per_line = p.arrows;
        for (const auto& st : p.starts) {
            const auto tr = sim::simulate(m, {st[0], st[1]}, times, o);
            render::polyline pl;
            for (const auto& x : tr.x) pl.push_back({x[0], x[1]});
            l.lines.push_back(std::move(pl));
        }
        out.layers.emplace_back(std::move(l));
    } else {
        // Level curves of the energy on a grid fine enough for the page (~1 pt per cell).
        render::contour_layer c;
        c.grid = energy_grid(m, p, std::clamp(int(sc.width_pt * p.position[2]), 60, 1200),
                             std::clamp(int(sc.height_pt * p.position[3]), 60, 1200));
        const auto [lo, hi] = std::minmax_element(c.grid.values.begin(), c.grid.values.end());
        c.levels = p.levels;
        if (c.levels.empty())
            for (int k = 0; k < p.level_count; ++k) c.levels.push_back(*lo + (*hi - *lo) * (k + 0.5) / p.level_count);
        c.s = solid();
        c.arrows_per_curve = p.arrows;
        c.direction = vector_field(m);
        c.inline_labels = p.level_labels;
        out.layers.emplace_back(std::move(c));
    }
    if (p.separatrix) {
        // H = w^2 exactly: v = +-2 w cos(phi/2), drawn from its closed form.
        const double w = std::sqrt(w2);
        render::line_layer sep;
        sep.s = highlight(sc);
        sep.lines = separatrix_curves(w, p.x.min, p.x.max, 4 * detail::samples_for(sc, p));
        out.layers.emplace_back(std::move(sep));
    }
}
double steps(const scene& sc, const panel_spec& p) {
    if (!p.trajectories) return 0;
    double fastest = 0;
    for (const auto& s : p.starts) fastest = std::max(fastest, std::fabs(s[1]));
    return integration_work(sc, fastest, double(p.starts.size()), p.duration, 1e-10);
}
}  // namespace

const panel_unit& phase_portrait_unit() {
    static const panel_unit u{panel_kind::phase_portrait, false,
        {"phase-portrait",
         "The phase plane (φ, v) of a single-pendulum model (Figures 3.1, 3.2, 4.1): level curves of the energy, or trajectories "
         "from given starts.",
         {x_phase_key(), y_phase_key(),
          {"curves", "string", "", "\"levels\"", "levels, trajectories", "what the curves are"},
          {"levels", "array of numbers", "1/s²", "evenly spaced levels", "at most 500", "the energies H of the level curves"},
          {"level_count", "integer", "", "12", "1 to 500", "without levels: this many levels evenly spaced over the range of H in the plot"},
          {"starts", "array of [φ0, v0]", "rad, rad/s", "none", "at most 1000; required with curves = \"trajectories\"", "the trajectories' starts"},
          {"duration", "time", "s", "10 s", "1e-6 to 1e6 s", "each trajectory's length"},
          {"separatrix", "boolean", "", "false", "simple model only", "the separatrix H = ω² highlighted"},
          {"arrows", "integer", "", "0", "0 to 20", "arrows a curve showing the direction of motion"},
          legend_key(),
          {"field", "string", "", "\"none\"", "none, quiver, streamlines", "the vector field (φ̇, v̇) drawn under the curves"},
          {"heatmap", "boolean", "", "false", "", "the energy as a heat map with a colour bar"},
          {"heatmap_label", "text", "", "H", "Pango markup", "the colour bar's label"},
          {"level_labels", "boolean", "", "false", "needs curves = \"levels\"", "each level's value written on its curve"}},
         "[[panel]]\nkind = \"phase-portrait\"\nx = { range = [\"-3pi\", \"3pi\"], ticks = \"pi\", label = \"<i>φ</i>\" }\n"
         "y = { range = [-8, 8], scale = \"linear\", label = \"<i>v</i>\" }\nlevels = [-9, -4.5, 1, 7.5, 14]\nseparatrix = true\narrows = 1\n",
         "../tests/references/fig-4-1.png"},
        parse, build, steps, x_axis_pixels_per_radian};
    return u;
}

}  // namespace kyvadlo::scene::panels
