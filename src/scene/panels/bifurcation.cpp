// The driven pendulum's bifurcation diagram: the stroboscopic phi after a transient against one
// parameter, a column of points per value. The columns are independent: they shard as a flip
// map's rows do (scene/shards.cpp), a column a row of the shards' grid.
#include "scene/panels/panel_unit.hpp"

#include "scene/panels/common.hpp"
#include "scene/panels/driven_panels.hpp"

#include <numbers>
#include <thread>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
struct bifurcation_options : panel_options {
    sim::stroboscope_options strobe;
    sim::drive_parameter param = sim::drive_parameter::drive;
    double from = 0, to = 0;
    int steps = 0;
    std::array<double, 2> start{0, 0};
};

constexpr double pi = std::numbers::pi;

const key_decl param_key = choice_key("param", "drive", {"drive", "omega_drive", "c"}, "the parameter along x: the drive's amplitude A, its frequency Ω, or the damping c");
const key_decl from_key = number_key("from", "number", quantity::plain, "required", 0, 1e6, "the parameter's first value (1/s², rad/s or 1/s)");
const key_decl to_key = number_key("to", "number", quantity::plain, "required", 0, 1e6, "the parameter's last value, above from");
const key_decl steps_key = integer_key("steps", 200, 2, 20000, "parameter values from `from` to `to`, both included: a column of points each");
key_decl start_key() { return {"start", "[φ0, φ̇0]", "rad, rad/s", "[0, 0]", "", "where every column's motion starts"}; }

sim::drive_parameter parameter_of(const std::string& name) {
    return name == "c" ? sim::drive_parameter::c : name == "omega_drive" ? sim::drive_parameter::omega_drive : sim::drive_parameter::drive;
}

void parse(const table_reader& r, panel_spec& p, bifurcation_options& own, const sim::model& m) {
    own.strobe = read_stroboscope_options(r, 64);
    own.param = parameter_of(r.choice(param_key));
    own.from = r.quantity(from_key);
    own.to = r.quantity(to_key);
    if (!(own.to > own.from)) r.fail("to", fmt::format("a value above from ({:g})", own.from));
    for (const auto& [key, v] : {std::pair{"from", own.from}, std::pair{"to", own.to}}) {
        try {
            (void)sim::with_parameter(m, own.param, v);
        } catch (const value_error& e) {
            r.fail(key, "allowed: " + e.allowed());
        }
    }
    own.steps = int(r.integer(steps_key));
    if (const auto* n = r.node("start")) own.start = read_driven_start(r, *n, "start");
    const bool c = own.param == sim::drive_parameter::c, w = own.param == sim::drive_parameter::omega_drive;
    p.x = read_axis(r, "x", quantity::plain, {own.from, own.to, render::axis_scale::linear, render::tick_kind::automatic,
                                              c ? "<i>c</i>" : w ? "<i>Ω</i>" : "<i>A</i>", c ? "1/s" : w ? "rad/s" : "1/s²"});
    p.y = read_axis(r, "y", quantity::angle, {-pi, pi, render::axis_scale::linear, render::tick_kind::pi, "<i>φ</i>"});
}

std::vector<double> values(const bifurcation_options& own) { return sim::parameter_values(own.from, own.to, std::size_t(own.steps)); }

// Columns [c0, c1) as the shards' rows: each column's points as phi, dphi pairs.
std::vector<double> compute(const scene& sc, const panel_spec&, const bifurcation_options& own, long c0, long c1) {
    const auto all = values(own);
    const std::span<const double> v(all.begin() + c0, all.begin() + c1);
    const int threads = int(std::max(1u, std::thread::hardware_concurrency()));
    const auto cols = sim::bifurcation_columns(sc.model, own.param, v, {own.start[0], own.start[1]}, own.strobe, threads);
    std::vector<double> out;
    out.reserve(std::size_t(c1 - c0) * std::size_t(own.strobe.points) * 2);
    for (const auto& c : cols)
        for (const auto& x : c) out.insert(out.end(), {x[0], x[1]});
    return out;
}

void build(const scene& sc, const panel_spec& p, const bifurcation_options& own, render::panel& out, render::figure&) {
    const auto flat = p.joined_rows ? *p.joined_rows : compute(sc, p, own, 0, own.steps);
    const auto v = values(own);
    const std::size_t per = std::size_t(own.strobe.points);
    std::vector<render::point> xy;
    xy.reserve(v.size() * per);
    for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t k = 0; k < per; ++k) xy.push_back({v[i], flat[2 * (i * per + k)]});
    out.layers.emplace_back(dots(std::move(xy), 0));
}

double steps(const scene& sc, const panel_spec&, const bifurcation_options& own) {
    return stroboscope_work(sc.model, own.strobe, double(own.steps));
}
long columns(const panel_spec&, const bifurcation_options& own) { return own.steps; }
long values_per_column(const panel_spec&, const bifurcation_options& own) { return 2L * own.strobe.points; }
}  // namespace

const panel_unit& bifurcation_unit() {
    static const panel_unit u = make_unit(kind<bifurcation_options>{
        .axes = true,
        .driven = true,
        .decl = {"bifurcation",
                 "The driven pendulum's bifurcation diagram: the stroboscopic φ (at t = 2πn/Ω, after a transient, wrapped to "
                 "[−π, π)) against the drive's amplitude, its frequency or the damping, a column of points per value. "
                 "`render --shard I/N` splits the columns and `merge` joins them.",
                 {axis_key("x", "parameter", "1/s², rad/s or 1/s", "range [from, to], label A, Ω or c"),
                  axis_key("y", "angle φ", "rad", "range [-π, π], π ticks, label φ"), param_key, from_key, to_key, steps_key,
                  start_key(), transient_key(), points_key(64), driven_tol_key()},
                 "[model]\nkind = \"driven\"\nl = 9.8\nc = 0.5\nomega_drive = 0.6666666666666666\n\n"
                 "[[panel]]\nkind = \"bifurcation\"\nfrom = 1.0\nto = 1.5\nsteps = 40\ntransient = 100\npoints = 16\ntol = 1e-8\n"
                 "x = { range = [1.0, 1.5], label = \"<i>A</i> [1/s²]\" }\n"
                 "y = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>φ</i>\" }\n",
                 "../tests/references/bifurcation.png"},
        .parse = parse, .build = build, .steps = steps,
        .shard_rows = columns, .shard_columns = values_per_column, .shard_compute = compute});
    return u;
}

}  // namespace kyvadlo::scene::panels
