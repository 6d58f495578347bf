// The driven pendulum's basins of attraction: for each start (phi0, dphi0) of a grid, the drift
// (turns per drive period) of the attractor its motion ends on, as a heat map. The grid's rows
// shard as a flip map's rows do (scene/shards.cpp).
#include "scene/panels/panel_unit.hpp"

#include "scene/panels/common.hpp"
#include "scene/panels/driven_panels.hpp"
#include "scene/unit_label.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

namespace kyvadlo::scene::panels {

namespace {
struct basins_options : panel_options {
    sim::stroboscope_options strobe;
    int size = 0;  // starts a side
};

constexpr double pi = std::numbers::pi;

const key_decl size_key = integer_key("size", 60, 2, 1000, "starts a side: the map has size × size starts, at the cells' centres");

void parse(const table_reader& r, panel_spec& p, basins_options& own, const sim::model&) {
    own.strobe = read_stroboscope_options(r, 9);
    if (own.strobe.points < 2) r.fail("points", "at least 2: the drift is measured between the first and the last");
    own.size = int(r.integer(size_key));
    p.x = read_axis(r, "x", quantity::angle, {-pi, pi, render::axis_scale::linear, render::tick_kind::pi, "<i>φ</i><sub>0</sub>"});
    p.y = read_axis(r, "y", quantity::angular_velocity, {-3.0, 3.0, render::axis_scale::linear, render::tick_kind::automatic, "<i>φ̇</i><sub>0</sub>"});
}

// The start of cell i of n over [lo, hi]: its centre.
double centre(double lo, double hi, int n, long i) { return lo + (hi - lo) * (double(i) + 0.5) / double(n); }

// Rows [r0, r1) (rows: dphi0; columns: phi0), row-major: each start's drift.
std::vector<double> compute(const scene& sc, const panel_spec& p, const basins_options& own, long r0, long r1) {
    const std::size_t n = std::size_t(own.size), rows = std::size_t(r1 - r0);
    std::vector<double> out(rows * n);
    const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
    sim::for_each_index(out.size(), threads, [&](std::size_t k) {
        const long j = r0 + long(k / n), i = long(k % n);
        const sim::initial_state s{centre(p.x.min, p.x.max, own.size, i), centre(p.y.min, p.y.max, own.size, j)};
        out[k] = sim::drift(sc.model, s, own.strobe);
    });
    return out;
}

void build(const scene& sc, const panel_spec& p, const basins_options& own, render::panel& out, render::figure&) {
    render::heatmap_layer h;
    h.grid.nx = h.grid.ny = own.size;
    h.grid.x0 = centre(p.x.min, p.x.max, own.size, 0);
    h.grid.x1 = centre(p.x.min, p.x.max, own.size, own.size - 1);
    h.grid.y0 = centre(p.y.min, p.y.max, own.size, 0);
    h.grid.y1 = centre(p.y.min, p.y.max, own.size, own.size - 1);
    h.grid.values = p.joined_rows ? *p.joined_rows : compute(sc, p, own, 0, own.size);
    // Symmetric about 0, in whole turns: rotating attractors either way sit at the ends. A
    // locked drift is a whole number to within the settling, which must not round it up.
    double top = 1.0;
    for (const double v : h.grid.values) top = std::fmax(top, std::ceil(std::fabs(v) - 1e-6));
    h.v_min = -top;
    h.v_max = top;
    h.bar_label = unit_label("drift", "turns / drive period", sc.style);
    out.layers.emplace_back(std::move(h));
}

double steps(const scene& sc, const panel_spec&, const basins_options& own) {
    return stroboscope_work(sc.model, own.strobe, double(own.size) * own.size);
}
double cells(const panel_spec&, const basins_options& own) { return std::pow(double(own.size), 2); }
long side(const panel_spec&, const basins_options& own) { return own.size; }
}  // namespace

const panel_unit& basins_unit() {
    static const panel_unit u = make_unit(kind<basins_options>{
        .axes = true,
        .driven = true,
        .decl = {"basins",
                 "The driven pendulum's basins of attraction: for each start (φ0, φ̇0) of a grid, the drift of the attractor its "
                 "motion ends on (φ's mean advance in turns per drive period over the kept stroboscopic points, after the "
                 "transient), as a heat map: attractors that rotate either way or oscillate take their own colour. "
                 "`render --shard I/N` splits its rows.",
                 {axis_key("x", "angle φ0", "rad", "range [-π, π], π ticks, label φ0"),
                  axis_key("y", "angular velocity φ̇0", "rad/s", "range [-3, 3] rad/s, label φ̇0"), size_key, transient_key(),
                  points_key(9), driven_tol_key()},
                 "[model]\nkind = \"driven\"\nl = 9.8\nc = 0.5\ndrive = 1.35\nomega_drive = 0.6666666666666666\n\n"
                 "[[panel]]\nkind = \"basins\"\nsize = 16\ntransient = 60\ntol = 1e-8\n"
                 "x = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>φ</i><sub>0</sub>\" }\n"
                 "y = { range = [-3, 3], label = \"<i>φ̇</i><sub>0</sub>\" }\n",
                 "../tests/references/basins.png"},
        .parse = parse, .build = build, .steps = steps, .grid_cells = cells,
        .shard_rows = side, .shard_columns = side, .shard_compute = compute});
    return u;
}

}  // namespace kyvadlo::scene::panels
