#include "scene/panels/panel_unit.hpp"

#include "scene/limits.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/curve_panel.hpp"
#include "sim/lyapunov.hpp"
#include "sim/models.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::scene::panels {

namespace {
struct lyapunov_energy_options : panel_options {
    double tol = 0;                // the integration's tolerance
    double duration = 0;           // s of each run
    int count = 0;                 // energies
    std::vector<double> energies;  // [min, max], J
    bool y_auto = false;           // the exponents' range from the exponents (none given)
};

const key_decl count_key = integer_key("count", 24, 1, 1000, "energies in that range");
const key_decl duration_key = number_key("duration", "time", quantity::time, 60.0, 1e-3, 1e6, "each exponent's horizon");

void parse(const table_reader& r, panel_spec& p, lyapunov_energy_options& own, const sim::model& m) {
    own.tol = read_chaos_tol(r, m);
    own.duration = r.quantity(duration_key);
    own.count = int(r.integer(count_key));
    own.energies = r.quantities("energies", quantity::plain);
    if (own.energies.size() != 2 || !(own.energies[1] > own.energies[0]) || !(std::fabs(own.energies[0]) <= 1e12 && std::fabs(own.energies[1]) <= 1e12))
        r.fail("energies", "expected [min, max] energies in J, min < max, each within ±1e12");
    p.x = read_axis(r, "x", quantity::plain,
                    {own.energies[0], own.energies[1], render::axis_scale::linear, render::tick_kind::automatic, "<i>E</i>", "J"});
    own.y_auto = !axis_has_range(r, "y");
    p.y = read_axis(r, "y", quantity::plain, {0, 1, render::axis_scale::linear, render::tick_kind::automatic, "<i>λ</i><sub>max</sub>", "1/s"});
}

void build(const scene& sc, const panel_spec&, const lyapunov_energy_options& own, render::panel& out, render::figure&) {
    // Starts from phi = gamma = 0 with phi' = gamma' = w: E = V(0, 0) + w^2 C.
    const sim::model& m = sc.model;
    const double v00 = sim::energy(m, {0, 0, 0, 0});
    const double c = 0.5 * (m.m1 + m.m2) * m.l1 * m.l1 + 0.5 * m.m2 * m.l2 * m.l2 + m.m2 * m.l1 * m.l2;
    render::line_layer l;
    l.marker = render::marker_kind::circle;
    l.marker_size_pt = 3;
    l.s.series = 0;
    render::polyline pl;
    for (int k = 0; k < own.count; ++k) {
        const double e = own.energies[0] + (own.energies[1] - own.energies[0]) * k / std::max(1, own.count - 1);
        if (e <= v00) continue;
        const double w = std::sqrt((e - v00) / c);
        sim::lyapunov_options lo;
        lo.t_end = own.duration;
        lo.tol = own.tol;
        pl.push_back({e, sim::largest_lyapunov(m, {0, w, 0, w}, lo).lambda_max});
    }
    l.lines.push_back(std::move(pl));
    out.layers.emplace_back(std::move(l));
    fit_ranges(false, own.y_auto, out);
}
// The variational method integrates 20 equations instead of 4.
double steps(const scene& sc, const panel_spec&, const lyapunov_energy_options& own) {
    const double e = own.energies.size() == 2 ? std::max(std::fabs(own.energies[0]), std::fabs(own.energies[1])) : 0;
    return 5 * integration_work(sc, speed_of_energy(sc.model, e), own.count, own.duration, own.tol);
}
}  // namespace

const panel_unit& lyapunov_energy_unit() {
    static const panel_unit u = make_unit(kind<lyapunov_energy_options>{
        .axes = true,
        .decl = {"lyapunov-energy",
         "The double pendulum's largest Lyapunov exponent against the energy, the orbits started from φ = γ = 0 with φ̇ = γ̇.",
         {axis_key("x", "energy", "J", "range the energies', label E [J]"),
          axis_key("y", "exponent", "1/s", "range fitted to the exponents, label λmax [1/s]"),
          {"energies", "[min, max] of numbers", "J", "required", "min < max, each within ±1e12", "the energy range"},
          count_key, duration_key, tol_key()},
         "[model]\nkind = \"double\"\n\n[[panel]]\nkind = \"lyapunov-energy\"\nenergies = [-15, 40]\ncount = 6\nduration = \"10s\"\n"
         "tol = 1e-8\nx = { range = [-20, 45], label = \"<i>E</i> (J)\" }\ny = { range = [0, 3], label = \"<i>λ</i> (1/s)\" }\n",
         "../tests/references/lyapunov-energy.png"},
        .parse = parse, .build = build, .steps = steps});
    return u;
}

}  // namespace kyvadlo::scene::panels
