#include "scene/panels/panel_unit.hpp"

#include "scene/build_figure.hpp"
#include "scene/panels/common.hpp"
#include "sim/exact_linear.hpp"
#include "sim/stability.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kyvadlo::scene::panels {

namespace {
// The linearised portrait's own keys.
struct linearized_options : panel_options {
    int arrows = 0;  // arrows per curve
};


constexpr double pi = std::numbers::pi;

const key_decl arrows_key = integer_key("arrows", 1, 0, 20, "arrows a curve");

void parse(const table_reader& r, panel_spec& p, linearized_options& own, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angular_velocity, p.y);
    own.arrows = int(r.integer(arrows_key));
    if (m.kind != sim::model_kind::simple && m.kind != sim::model_kind::damped)
        r.fail("kind", "the linearised portrait is drawn for the simple or damped model");
}

void build(const scene& sc, const panel_spec& p, const linearized_options& own, render::panel& out, render::figure&) {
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
    curves.arrows_per_line = own.arrows;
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
}  // namespace

const panel_unit& linearized_portrait_unit() {
    static const panel_unit u = make_unit(kind<linearized_options>{
        .axes = true,
        .decl = {"linearized-portrait",
         "The simple or damped model linearised about each equilibrium φ = kπ, each in its own band of the φ axis (Figures 4.5, 4.6).",
         {x_phase_key(), y_phase_key(), arrows_key},
         "[[panel]]\nkind = \"linearized-portrait\"\nx = { range = [\"-3pi\", \"3pi\"], ticks = \"pi\" }\ny = { range = [-8, 8] }\n",
         "../tests/references/fig-4-5.png"},
        .parse = parse, .build = build, .pixels_per_radian = x_axis_pixels_per_radian});
    return u;
}

}  // namespace kyvadlo::scene::panels
