// Resonance curves: the linear-driven model's exact steady-state amplitude against the drive
// frequency, and beside it the driven pendulum's amplitude measured after its transient, whose
// peak bends towards lower frequencies as the swing grows (the pendulum is softening).
#include "scene/panels/panel_unit.hpp"

#include "scene/limits.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/driven_panels.hpp"
#include "sim/resonance.hpp"

#include <algorithm>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
struct resonance_options : panel_options {
    int samples = 0, measured = 0, transient = 0, periods = 0;
    double tol = 0;
};

const key_decl samples_key = integer_key("samples", 400, 2, 20000, "drive frequencies of the exact curve, across the x axis' range");
const key_decl measured_key = integer_key("measured", 24, 0, 400, "drive frequencies at which the pendulum's amplitude is measured, across the x axis' range, both ends included");
const key_decl periods_key = integer_key("periods", 20, 1, 10000, "drive periods after the transient over which the largest |φ| is taken");
const key_decl transient_periods_key = integer_key("transient", 200, 0, 100000, "drive periods from rest left out before the amplitude is measured");

// n frequencies from lo to hi, both included, each formed from its index.
std::vector<double> frequencies(double lo, double hi, int n) {
    std::vector<double> w(std::size_t(std::max(n, 0)));
    for (int i = 0; i < n; ++i) w[std::size_t(i)] = n == 1 ? lo : lo + (hi - lo) * double(i) / double(n - 1);
    return w;
}

void parse(const table_reader& r, panel_spec& p, resonance_options& own, const sim::model& m) {
    own.samples = int(r.integer(samples_key));
    own.measured = int(r.integer(measured_key));
    own.transient = int(r.integer(transient_periods_key));
    own.periods = int(r.integer(periods_key));
    own.tol = r.quantity(driven_tol_key());
    const double w = m.omega();
    p.x = read_axis(r, "x", quantity::angular_velocity, {0.5 * w, 1.5 * w, render::axis_scale::linear, render::tick_kind::automatic, "<i>Ω</i>", "rad/s"});
    if (!(p.x.min > 0.0)) r.fail("x", fmt::format("a range of drive frequencies above 0 rad/s (from {:g})", p.x.min));
    // The exact curve's largest value over the range, for the default y range.
    double top = 0.0;
    for (const double v : frequencies(p.x.min, p.x.max, own.samples)) top = std::max(top, sim::linear_steady_amplitude(m, v));
    p.y = read_axis(r, "y", quantity::angle, {0.0, top > 0.0 ? 1.1 * top : 1.0, render::axis_scale::linear, render::tick_kind::automatic, "|<i>φ</i>|<sub>max</sub>", "rad"});
}

void build(const scene& sc, const panel_spec& p, const resonance_options& own, render::panel& out, render::figure&) {
    const bool cs = sc.lang == "cs";
    std::vector<render::point> curve;
    for (const double v : frequencies(p.x.min, p.x.max, own.samples)) curve.push_back({v, sim::linear_steady_amplitude(sc.model, v)});
    render::line_layer exact;
    exact.lines.push_back(std::move(curve));
    exact.s.series = 0;
    exact.legend = cs ? "lineární, přesně" : "linear, exact";
    out.layers.emplace_back(std::move(exact));
    if (own.measured == 0) return;
    std::vector<render::point> marks;
    for (const double v : frequencies(p.x.min, p.x.max, own.measured))
        marks.push_back({v, sim::measured_amplitude(sc.model, v, own.transient, own.periods, own.tol)});
    render::line_layer pendulum;
    pendulum.line = false;
    pendulum.marker = render::marker_kind::circle;
    pendulum.marker_size_pt = 3.5;
    pendulum.s.series = 1;
    pendulum.legend = cs ? "kyvadlo, změřeno" : "pendulum, measured";
    pendulum.lines.push_back(std::move(marks));
    out.layers.emplace_back(std::move(pendulum));
}

double steps(const scene& sc, const panel_spec& p, const resonance_options& own) {
    const double seconds = double(own.transient + own.periods) * 2.0 * std::numbers::pi / p.x.min;
    return trajectory_steps(sc.model.omega(), 0.0, double(own.measured), seconds, own.tol);
}
}  // namespace

const panel_unit& resonance_unit() {
    static const panel_unit u = make_unit(kind<resonance_options>{
        .axes = true,
        .driven = true,
        .decl = {"resonance",
                 "Resonance curves: the steady-state amplitude A/√((ω² − Ω²)² + (cΩ)²) of the linear driven oscillator "
                 "against the drive frequency Ω (exact), and as markers the driven pendulum's amplitude, the largest |φ| "
                 "after a transient from rest, at a set of Ω: its peak bends to lower Ω as the swing grows.",
                 {axis_key("x", "drive frequency Ω", "rad/s", "range [ω/2, 3ω/2], label Ω"),
                  axis_key("y", "amplitude", "rad", "range [0, 1.1 × the exact curve's largest]"), samples_key, measured_key,
                  transient_periods_key, periods_key, driven_tol_key()},
                 "[model]\nkind = \"driven\"\nl = 9.8\nc = 0.1\ndrive = 0.06\n\n"
                 "[[panel]]\nkind = \"resonance\"\nmeasured = 12\ntransient = 100\ntol = 1e-8\n"
                 "x = { range = [0.7, 1.2], label = \"<i>Ω</i> [rad/s]\" }\n"
                 "y = { range = [0, 0.7], label = \"|<i>φ</i>|<sub>max</sub> [rad]\" }\nlegend = \"top-left\"\n",
                 "../tests/references/resonance.png"},
        .parse = parse, .build = build, .steps = steps});
    return u;
}

}  // namespace kyvadlo::scene::panels
