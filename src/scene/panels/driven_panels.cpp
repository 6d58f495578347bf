#include "scene/panels/driven_panels.hpp"

#include "scene/limits.hpp"

#include <numbers>

namespace kyvadlo::scene::panels {

key_decl transient_key() {
    return integer_key("transient", 300, 0, 100000, "drive periods left out before the first point, for the motion to settle on its attractor");
}
key_decl driven_tol_key() {
    return number_key("tol", "number", quantity::plain, 1e-10, 1e-14, 1e-3, "the integration's absolute tolerance a step (dop853)");
}
key_decl points_key(long long def) {
    return integer_key("points", def, 1, 100000, "stroboscopic points kept, one a drive period at t = 2πn/Ω");
}

sim::stroboscope_options read_stroboscope_options(const table_reader& r, long long default_points) {
    sim::stroboscope_options o;
    o.transient = int(r.integer(transient_key()));
    o.points = int(r.integer(points_key(default_points)));
    o.tol = r.quantity(driven_tol_key());
    return o;
}

std::array<double, 2> read_driven_start(const table_reader& r, const toml::node& e, std::string_view key) {
    const auto* pair = e.as_array();
    if (!pair || pair->size() != 2) r.fail_at(e, key, "expected [phi0, dphi0], e.g. [\"30deg\", 0]");
    return {r.quantity_of(*pair->get(0), key, quantity::angle), r.quantity_of(*pair->get(1), key, quantity::angular_velocity)};
}

render::line_layer dots(std::vector<render::point> pts, int series) {
    render::line_layer l;
    l.line = false;
    l.marker = render::marker_kind::circle;
    l.marker_size_pt = 0.9;
    l.s.series = series;
    l.lines.push_back(std::move(pts));
    return l;
}

double stroboscope_work(const sim::model& m, const sim::stroboscope_options& o, double runs) {
    const double seconds = double(o.transient + o.points) * 2.0 * std::numbers::pi / m.omega_drive;
    return trajectory_steps(m.omega(), 0.0, runs, seconds, o.tol);
}

}  // namespace kyvadlo::scene::panels
