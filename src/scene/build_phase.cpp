// Phase portraits (Figures 3.1, 3.2, 4.1) and portraits of the model linearised about each
// equilibrium (Figures 4.5, 4.6).
#include "scene/build_figure.hpp"
#include "scene/panels/common.hpp"
#include "sim/exact_linear.hpp"
#include "sim/simulate.hpp"
#include "sim/stability.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace kyvadlo::scene::detail {

namespace {

constexpr double pi = std::numbers::pi;

render::stroke highlight(const scene& sc) {
    render::stroke s;
    s.c = sc.style.highlight;
    s.width_pt = sc.style.highlight_width_pt;
    s.dash_pt = std::vector<double>{};
    return s;
}

render::stroke solid(int series = 0) {
    render::stroke s;
    s.series = series;
    s.dash_pt = std::vector<double>{};
    return s;
}

// The model's vector field (phi', v') at a point of the phase plane, from the same equations
// that are integrated.
std::function<render::point(render::point)> vector_field(const sim::model& m) {
    const bool linear = m.kind == sim::model_kind::linear || m.kind == sim::model_kind::linear_damped;
    if (linear) {
        const auto rhs = sim::make_linear_rhs(m);
        return [rhs](render::point q) {
            sim::state2 x{q.x, q.y}, dx{};
            rhs(x, dx, 0.0);
            return render::point{dx[0], dx[1]};
        };
    }
    const auto rhs = sim::make_pendulum_rhs(m);
    return [rhs](render::point q) {
        sim::state2 x{q.x, q.y}, dx{};
        rhs(x, dx, 0.0);
        return render::point{dx[0], dx[1]};
    };
}


}  // namespace

void build_phase_portrait(const scene& sc, const panel_spec& p, render::panel& out) {
    const sim::model& m = sc.model;
    const double w2 = m.g / m.l;
    if (p.heatmap) {
        // One cell per ~3 pt: smooth to the eye, compact in vector files.
        render::heatmap_layer h;
        h.grid = panels::energy_grid(m, p, std::clamp(int(sc.width_pt * p.position[2] / 3), 20, 600),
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
        const int n = std::max(400, 4 * samples_for(sc, p));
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
        c.grid = panels::energy_grid(m, p, std::clamp(int(sc.width_pt * p.position[2]), 60, 1200),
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
        sep.lines = panels::separatrix_curves(w, p.x.min, p.x.max, 4 * samples_for(sc, p));
        out.layers.emplace_back(std::move(sep));
    }
}

void build_linearized_portrait(const scene& sc, const panel_spec& p, render::panel& out) {
    // Each equilibrium's linearisation x' = J (x - x*) drawn in its own band
    // |phi - phi*| < pi/2, with J computed by the simulation stage.
    const auto eqs = sim::equilibria(sc.model);
    const auto& bottom = eqs[0];
    const auto& top = eqs[1];
    auto jac = [](const sim::equilibrium& e) {
        return std::array<double, 4>{e.jacobian[0][0], e.jacobian[0][1], e.jacobian[1][0], e.jacobian[1][1]};
    };
    const double vmax = std::max(std::fabs(p.y.min), std::fabs(p.y.max));
    const double half = 0.5 * pi;
    render::line_layer curves, separatrices;
    curves.s = solid();
    curves.arrows_per_line = p.arrows;
    separatrices.s = highlight(sc);
    separatrices.arrows_per_line = 0;

    // A trajectory of the linear flow from x0 (relative to the equilibrium), cut where it
    // leaves the band or the plot.
    auto trace = [&](const std::array<double, 4>& J, double centre, double dphi0, double v0, double t_end) {
        render::polyline pl;
        const int n = 2000;
        for (int i = 0; i <= n; ++i) {
            const double t = t_end * i / n;
            const sim::state2 x = sim::linear_flow(J, {dphi0, v0}, t);
            if (std::fabs(x[0]) > half * 1.0001 || std::fabs(x[1]) > vmax * 1.0001 || !std::isfinite(x[0])) {
                if (i > 0) break;
                continue;
            }
            pl.push_back({centre + x[0], x[1]});
        }
        if (pl.size() > 1) curves.lines.push_back(std::move(pl));
    };

    const long kmin = long(std::floor(p.x.min / pi)) - 1, kmax = long(std::ceil(p.x.max / pi)) + 1;
    for (long k = kmin; k <= kmax; ++k) {
        const double centre = double(k) * pi;
        if (centre + half < p.x.min || centre - half > p.x.max) continue;
        const bool is_bottom = k % 2 == 0;
        const auto J = jac(is_bottom ? bottom : top);
        const double tr = J[0] + J[3], det = J[0] * J[3] - J[1] * J[2];
        if (is_bottom) {
            const double w = std::sqrt(std::fabs(det));
            if (tr == 0.0) {
                // Centre: closed orbits through (a, 0), one period each.
                for (int i = 1; i <= 5; ++i) trace(J, centre, half * i / 5.5, 0.0, 2 * pi / w * 1.001);
            } else {
                // Focus: spirals from the band's edges into the equilibrium.
                for (int i = 0; i < 6; ++i) {
                    const double th = 2 * pi * i / 6 + 0.3;
                    const double a = half * 0.97 * std::cos(th), b = vmax * 0.97 * std::sin(th);
                    trace(J, centre, a, b, 12 * 2 * pi / w);
                }
            }
        } else {
            // Saddle: trajectories entering from the band's edges, and the eigenvector lines.
            const double tmax = 20.0 / std::sqrt(std::fabs(det));
            for (int i = 1; i <= 4; ++i) {
                const double f = i / 4.5;
                trace(J, centre, -half, f * vmax, tmax);   // left edge, moving right
                trace(J, centre, half, -f * vmax, tmax);   // right edge, moving left
                trace(J, centre, -half * f, vmax, tmax);   // top edge
                trace(J, centre, half * f, -vmax, tmax);   // bottom edge
            }
            const double half_tr = 0.5 * tr, root = std::sqrt(half_tr * half_tr - det);
            for (double lam : {half_tr + root, half_tr - root}) {
                // Eigenvector (1, lam) when J = [[0, 1], [., .]].
                render::polyline pl{{centre - half, -half * lam}, {centre + half, half * lam}};
                separatrices.lines.push_back(std::move(pl));
            }
        }
    }
    // Band boundaries, thin and grey.
    render::line_layer bands;
    bands.s.c = sc.style.grid_color;
    bands.s.width_pt = sc.style.axis_width_pt;
    bands.s.dash_pt = std::vector<double>{2, 2};
    for (long k = kmin; k <= kmax; ++k) {
        const double b = (double(k) + 0.5) * pi;
        if (b > p.x.min && b < p.x.max) bands.lines.push_back({{b, p.y.min}, {b, p.y.max}});
    }
    out.layers.emplace_back(std::move(bands));
    out.layers.emplace_back(std::move(curves));
    out.layers.emplace_back(std::move(separatrices));
}

}  // namespace kyvadlo::scene::detail
