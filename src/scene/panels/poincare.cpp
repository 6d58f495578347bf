#include "scene/panels/panel_unit.hpp"

#include "scene/limits.hpp"
#include "scene/panels/common.hpp"
#include "sim/models.hpp"
#include "sim/poincare.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
struct poincare_options : panel_options {
    double tol = 0;         // the integration's tolerance
    double duration = 0;    // s of each orbit
    int count = 0;          // orbits
    double energy = 0;      // J
};

const key_decl energy_key = number_key("energy", "number", quantity::plain, "required", -1e12, 1e12,
                                       "the orbits' energy T + V, with V = -(m1 + m2) g l1 cos φ - m2 g l2 cos γ (0 at the pivot's height)");
const key_decl count_key = integer_key("count", 12, 1, 1000,
                                       "orbits, started on the section at φ = 0, γ̇ = 0, γ evenly spread over (-π, π) where the energy reaches, φ̇ > 0 from the energy");
const key_decl duration_key = number_key("duration", "time", quantity::time, 300.0, 1e-3, 1e6, "each orbit's length");

void parse(const table_reader& r, panel_spec& p, poincare_options& own, const sim::model& m) {
    own.tol = read_chaos_tol(r, m);
    own.duration = r.quantity(duration_key);
    own.count = int(r.integer(count_key));
    if (!r.has("energy")) r.fail("energy", "a Poincare section needs the energy (J)");
    own.energy = r.quantity(energy_key);
    // Below V(0, 0) no motion exists; at it the pendulum hangs at rest and never crosses.
    const double least = sim::energy(m, {0, 0, 0, 0});  // V(0, 0)
    if (!(own.energy > least))
        r.fail("energy", fmt::format("{:g} J is at or below the least energy V(0, 0) = -(m1 + m2) g l1 - m2 g l2 = {:.4g} J of this model, "
                                     "where the pendulum hangs at rest (V = 0 at the pivot's height); give more",
                                     own.energy, least));
    // The section lives in (gamma, gamma'): gamma over a turn, gamma' within the largest speed
    // the energy allows, sqrt(2 T (m1 + m2) / (m1 m2 l2^2)) with all of T = E - V(0, 0) in it.
    const double top = std::sqrt(2 * (own.energy - least) * (m.m1 + m.m2) / (m.m1 * m.m2 * m.l2 * m.l2));
    p.x = read_axis(r, "x", quantity::angle, {-std::numbers::pi, std::numbers::pi, render::axis_scale::linear, render::tick_kind::pi, "<i>γ</i>"});
    p.y = read_axis(r, "y", quantity::angular_velocity,
                    {-1.05 * top, 1.05 * top, render::axis_scale::linear, render::tick_kind::automatic, "<i>γ̇</i>", "rad/s"});
}

// One series a start, evenly spread in gamma over (-pi, pi) at the given energy.
void build(const scene& sc, const panel_spec&, const poincare_options& own, render::panel& out, render::figure&) {
    const sim::model& m = sc.model;
    int series = 0;
    for (int k = 0; k < own.count; ++k) {
        const double g0 = -std::numbers::pi + 2 * std::numbers::pi * (k + 0.5) / own.count;
        sim::initial_state s;
        if (!sim::section_start(m, own.energy, g0, s)) continue;
        const auto pts = sim::poincare_section(m, s, own.duration, own.tol);
        render::line_layer l;
        l.line = false;
        l.marker = render::marker_kind::circle;
        l.marker_size_pt = 1.1;
        l.s.series = series++;
        render::polyline pl;
        for (const auto& q : pts) pl.push_back({q[0], q[1]});
        l.lines.push_back(std::move(pl));
        out.layers.emplace_back(std::move(l));
    }
}
double steps(const scene& sc, const panel_spec&, const poincare_options& own) {
    return integration_work(sc, speed_of_energy(sc.model, own.energy), own.count, own.duration, own.tol);
}
}  // namespace

const panel_unit& poincare_unit() {
    static const panel_unit u = make_unit(kind<poincare_options>{
        .axes = true,
        .decl = {"poincare", "A Poincaré section of the double pendulum: the crossings of φ = 0 with φ̇ > 0 in (γ, γ̇), for orbits of one energy.",
         {axis_key("x", "angle γ", "rad", "range [-π, π] with π ticks, label γ"),
          axis_key("y", "angular velocity γ̇", "rad/s", "range ±1.05 of the largest γ̇ the energy allows, label γ̇ [rad/s]"),
          with_allowed(with_unit(energy_key, "J"), "above V(0, 0) = -(m1 + m2) g l1 - m2 g l2"),
          count_key, duration_key, tol_key()},
         "[model]\nkind = \"double\"\n\n[[panel]]\nkind = \"poincare\"\nenergy = -15\ncount = 4\nduration = \"30s\"\ntol = 1e-8\n"
         "x = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>γ</i>\" }\ny = { range = [-8, 8], label = \"<i>γ̇</i>\" }\n",
         "../tests/references/poincare.png"},
        .parse = parse, .build = build, .steps = steps, .pixels_per_radian = x_axis_pixels_per_radian});
    return u;
}

}  // namespace kyvadlo::scene::panels
