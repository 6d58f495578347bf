// The driven pendulum's stroboscopic (Poincare) section: (phi, dphi) at t = 2 pi n / W after a
// transient, for one or many starts.
#include "scene/panels/panel_unit.hpp"

#include "scene/panels/common.hpp"
#include "scene/panels/driven_panels.hpp"

#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
struct stroboscope_options : panel_options {
    sim::stroboscope_options strobe;
    std::vector<std::array<double, 2>> starts;  // (phi0, dphi0)
};

constexpr double pi = std::numbers::pi;

key_decl starts_key() {
    return {"starts", "array of [φ0, φ̇0]", "rad, rad/s", "[[0, 0]]", "1 to 100 pairs", "where the motions start, a series of points each"};
}

void parse(const table_reader& r, panel_spec& p, stroboscope_options& own, const sim::model& m) {
    own.strobe = read_stroboscope_options(r, 2000);
    if (const auto* n = r.node("starts")) {
        const auto* arr = n->as_array();
        if (!arr || arr->empty() || arr->size() > 100) r.fail("starts", "expected 1 to 100 [phi0, dphi0] pairs");
        for (const auto& e : *arr) own.starts.push_back(read_driven_start(r, e, "starts"));
    } else {
        own.starts.push_back({0.0, 0.0});
    }
    for (const auto& s : own.starts) {
        try {
            sim::validate(m, {s[0], s[1]});
        } catch (const value_error& e) {
            r.fail("starts", "allowed: " + e.allowed());
        }
    }
    p.x = read_axis(r, "x", quantity::angle, {-pi, pi, render::axis_scale::linear, render::tick_kind::pi, "<i>φ</i>"});
    p.y = read_axis(r, "y", quantity::angular_velocity, default_y(m));
}

void build(const scene& sc, const panel_spec&, const stroboscope_options& own, render::panel& out, render::figure& fig) {
    int series = 0;
    for (const auto& s : own.starts) {
        const auto pts = sim::stroboscope(sc.model, {s[0], s[1]}, own.strobe);
        std::vector<render::point> xy;
        xy.reserve(pts.size());
        for (const auto& q : pts) xy.push_back({q[0], q[1]});
        out.layers.emplace_back(dots(std::move(xy), series++));
        // The orbit's period, as the bifurcation command and the tests find it.
        if (pts.size() >= 32) {
            const int period = sim::stroboscopic_period(pts, 16, 1e-6);
            fig.notes.push_back(fmt::format("{}: the stroboscopic orbit from ({:g}, {:g}) {}", sc.name, s[0], s[1],
                                            period > 0 ? fmt::format("has period {} (points repeat within 1e-6)", period)
                                                       : "has no period up to 16 drive periods"));
        }
    }
}

double steps(const scene& sc, const panel_spec&, const stroboscope_options& own) {
    return stroboscope_work(sc.model, own.strobe, double(own.starts.size()));
}
}  // namespace

const panel_unit& stroboscope_unit() {
    static const panel_unit u = make_unit(kind<stroboscope_options>{
        .axes = true,
        .driven = true,
        .decl = {"stroboscope",
                 "The driven pendulum's stroboscopic (Poincaré) section: (φ, φ̇) at t = 2πn/Ω after a transient, φ wrapped to "
                 "[−π, π), a series of points for each start; a strange attractor in chaos.",
                 {axis_key("x", "angle φ", "rad", "range [-π, π], π ticks, label φ"), y_phase_key(), starts_key(),
                  transient_key(), points_key(2000), driven_tol_key()},
                 "[model]\nkind = \"driven\"\nl = 9.8\nc = 0.5\ndrive = 1.5\nomega_drive = 0.6666666666666666\n\n"
                 "[[panel]]\nkind = \"stroboscope\"\ntransient = 50\npoints = 300\ntol = 1e-8\n"
                 "x = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>φ</i>\" }\n"
                 "y = { range = [-1, 3], label = \"<i>φ̇</i>\" }\n",
                 "../tests/references/stroboscope.png"},
        .parse = parse, .build = build, .steps = steps, .pixels_per_radian = x_axis_pixels_per_radian});
    return u;
}

}  // namespace kyvadlo::scene::panels
