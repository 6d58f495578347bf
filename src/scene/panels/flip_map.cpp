#include "scene/panels/flip_map.hpp"

#include "scene/build_figure.hpp"
#include "scene/limits.hpp"
#include "scene/panels/common.hpp"

#include <cmath>

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angle, p.y);
    read_chaos_common(r, p, m);
    p.size = int(r.integer("size", 120, 2, 4000));
    p.t_max = r.quantity("t_max", quantity::time, 0.0, 0.0, 1e6);
    if (p.t_max == 0) p.t_max = 100 * std::sqrt(m.l1 / m.g);  // not given (or 0): 100 time units
    if (!r.has("x")) p.x = {-3.14159265358979, 3.14159265358979, render::axis_scale::linear, render::tick_kind::pi, "<i>φ</i><sub>0</sub>"};
    if (!r.has("y")) p.y = {-3.14159265358979, 3.14159265358979, render::axis_scale::linear, render::tick_kind::pi, "<i>γ</i><sub>0</sub>"};
    p.x.q = p.y.q = quantity::angle;  // annotations are written in the axes' units
}

double steps(const scene& sc, const panel_spec& p) { return integration_work(sc, 0, double(p.size) * p.size, p.t_max, p.tol); }
}  // namespace

const panel_unit& flip_map_unit() {
    static const panel_unit u{panel_kind::flip_map, false,
        {"flip-map",
         "The double pendulum's flip-time map: from rest at (φ0, γ0), the time until either arm first passes over the top, as a "
         "heat map with a colour bar.",
         {annotation_key(), axis_key("x", "angle", "rad", "range [-π, π], π ticks, label φ0 (without x: all of these)"),
          axis_key("y", "angle", "rad", "range [-π, π], π ticks, label γ0 (without y: all of these)"),
          {"size", "integer", "", "120", "2 to 4000", "starts a side: the map has size × size starts"},
          {"t_max", "time", "s", "100 √(l1/g)", "0 to 1e6 s (0: the default)", "how long each start is followed"}, tol_key()},
         "[model]\nkind = \"double\"\n\n[[panel]]\nkind = \"flip-map\"\nsize = 24\nt_max = \"10s\"\ntol = 1e-6\n"
         "x = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>φ</i><sub>0</sub>\" }\n"
         "y = { range = [\"-pi\", \"pi\"], ticks = \"pi\", label = \"<i>γ</i><sub>0</sub>\" }\n",
         "../tests/references/flip-map.png"},
        parse, detail::build_flip_map, steps};
    return u;
}

}  // namespace kyvadlo::scene::panels
