#include "scene/panels/panel_unit.hpp"

#include "scene/build_figure.hpp"
#include "scene/limits.hpp"
#include "scene/panels/common.hpp"
#include "sim/flip_map.hpp"
#include "sim/lyapunov.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
struct flip_map_options : panel_options {
    int size = 120;    // starts per side
    double t_max = 0;  // the longest time, s
    double tol = 1e-8; // the integration's tolerance
};

constexpr double pi = std::numbers::pi;

// The colour bar spans 0 to log10(t_max): every flip time the map can hold, whatever the
// starts happen to reach.
render::heatmap_layer flip_heatmap(const sim::flip_map& fm, const sim::model& m, double t_max) {
    render::heatmap_layer h;
    h.grid.nx = h.grid.ny = fm.size;
    h.grid.x0 = h.grid.y0 = sim::flip_map_angle(fm.size, 0);
    h.grid.x1 = h.grid.y1 = sim::flip_map_angle(fm.size, fm.size - 1);
    const double unit = std::sqrt(m.l1 / m.g);
    for (double t : fm.t_flip)
        h.grid.values.push_back(t > 0 ? std::log10(t / unit) : std::numeric_limits<double>::quiet_NaN());
    h.v_min = 0;
    h.v_max = std::max(1.0, std::log10(t_max / unit));
    h.bar_label = "log<sub>10</sub>(<i>t</i><sub>flip</sub> / √(<i>l</i><sub>1</sub>/<i>g</i>))";
    return h;
}

void build(const scene& sc, const panel_spec& p, const flip_map_options& own, render::panel& out, render::figure& fig) {
    const sim::model& m = sc.model;
    const double t_max = own.t_max;
    sim::flip_map fm;
    if (p.joined_rows) {  // joined from shards
        fm.size = own.size;
        fm.t_flip = *p.joined_rows;
    } else {
        fm = sim::compute_flip_map(m, own.size, t_max, own.tol, 0);
    }
    out.equal_aspect = true;
    out.layers.emplace_back(flip_heatmap(fm, m, t_max));
    // Chaotic starts lose their individual flip times past the predictability horizon.
    sim::lyapunov_options lo;
    lo.t_end = std::min(100.0, t_max);
    lo.tol = own.tol;
    const double lambda = sim::largest_lyapunov(m, {2 * pi / 3, 0, 2 * pi / 3, 0}, lo).lambda_max;
    const double horizon = sim::predictability_horizon(lambda, own.tol, 0.1);
    fig.notes.push_back(fmt::format(
        "{}: flip times past the predictability horizon {:.3g} s (lambda = {:.3g} 1/s at phi0 = gamma0 = 120 deg, tolerance "
        "{:g}, display limit 0.1 rad) are not individually trustworthy; {} shows times up to {:g} s",
        sc.name, horizon, lambda, own.tol, horizon < t_max ? "the map" : "the map stays within it:", t_max));
}


const key_decl size_key = integer_key("size", 120, 2, 4000, "starts a side: the map has size × size starts");
const key_decl t_max_key =
    with_allowed(number_key("t_max", "time", quantity::time, "100 √(l1/g)", 0, 1e6, "how long each start is followed"), "0 to 1e6 s (0: the default)");

void parse(const table_reader& r, panel_spec& p, flip_map_options& own, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angle, p.y);
    own.tol = read_chaos_tol(r, m);
    own.size = int(r.integer(size_key));
    own.t_max = r.quantity(t_max_key, 0.0);
    if (own.t_max == 0) own.t_max = sim::default_flip_t_max(m);  // not given (or 0)
    if (!r.has("x")) p.x = {-3.14159265358979, 3.14159265358979, render::axis_scale::linear, render::tick_kind::pi, "<i>φ</i><sub>0</sub>"};
    if (!r.has("y")) p.y = {-3.14159265358979, 3.14159265358979, render::axis_scale::linear, render::tick_kind::pi, "<i>γ</i><sub>0</sub>"};
    p.x.q = p.y.q = quantity::angle;  // annotations are written in the axes' units
}

double steps(const scene& sc, const panel_spec&, const flip_map_options& own) {
    return integration_work(sc, 0, double(own.size) * own.size, own.t_max, own.tol);
}
double cells(const panel_spec&, const flip_map_options& own) { return std::pow(double(own.size), 2); }

long side(const panel_spec&, const flip_map_options& own) { return own.size; }
std::vector<double> rows(const scene& sc, const panel_spec&, const flip_map_options& own, long r0, long r1) {
    const auto fm = sim::compute_flip_map(sc.model, own.size, own.t_max, own.tol, 0, int(r0), int(r1));
    return {fm.t_flip.begin() + r0 * own.size, fm.t_flip.begin() + r1 * own.size};
}
}  // namespace

const panel_unit& flip_map_unit() {
    static const panel_unit u = make_unit(kind<flip_map_options>{
        .axes = true,
        .decl = {"flip-map",
         "The double pendulum's flip-time map: from rest at (φ0, γ0), the time until either arm first passes over the top, as a "
         "heat map with a colour bar.",
         {axis_key("x", "angle", "rad", "range [-π, π], π ticks, label φ0 (without x: all of these)"),
          axis_key("y", "angle", "rad", "range [-π, π], π ticks, label γ0 (without y: all of these)"),
          size_key, t_max_key, tol_key()},
         "[model]\nkind = \"double\"\n\n[[panel]]\nkind = \"flip-map\"\nsize = 24\nt_max = \"10s\"\ntol = 1e-6\n"
         "x = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>φ</i><sub>0</sub>\" }\n"
         "y = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>γ</i><sub>0</sub>\" }\n",
         "../tests/references/flip-map.png"},
        .parse = parse, .build = build, .steps = steps, .grid_cells = cells,
        .shard_rows = side, .shard_columns = side, .shard_compute = rows});
    return u;
}

}  // namespace kyvadlo::scene::panels
