#include "scene/panels/computed_curves.hpp"

#include "scene/model_reader.hpp"
#include "scene/panels/common.hpp"
#include "sim/models.hpp"
#include "sim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {

const std::vector<std::string> quantities{"phi", "dphi", "gamma", "dgamma", "energy", "energy-above-minimum", "energy-error"};

std::vector<std::string> method_list() {
    std::vector<std::string> names;
    const std::string all = sim::method_names();
    for (std::size_t a = 0; a < all.size();) {
        const std::size_t b = std::min(all.find(", ", a), all.size());
        names.push_back(all.substr(a, b - a));
        a = b + 2;
    }
    return names;
}

key_decl quantity_key() {
    return with_allowed(choice_key("quantity", "phi", quantities, "what is drawn against time; energy-above-minimum is E − E_min (zero at rest at the bottom), "
                                    "energy-error is |E(t) − E(0)| / |E(0)|"),
                        "phi, dphi, gamma, dgamma (double model), energy, energy-above-minimum, energy-error (undamped models)");
}
key_decl method_key() {
    return with_allowed(choice_key("method", "auto", method_list(), "the integration method (numerics.md)"),
                        sim::method_names() + "; those that apply to the curve's model");
}
key_decl curve_tol_key() {
    return number_key("tol", "number", quantity::plain, 1e-10, 1e-14, 1e-3,
                      "the adaptive methods' tolerance; for rk4 and symplectic without step, the step (T/2π) tol^(1/4)");
}
key_decl step_key() {
    return with_allowed(number_key("step", "time", quantity::time, "(T/2π) tol^(1/4)", 1e-6, 10, "the fixed step"),
                        "1e-6 to 10 s; only with rk4 and symplectic");
}

}  // namespace

std::vector<key_decl> computed_curve_keys() {
    return {quantity_key(),
         {"start", "[phi0, dphi0] or [phi0, dphi0, gamma0, dgamma0]", "rad, rad/s", "required", "four values for the double model",
          "the motion's initial state"},
         {"model", "string or table", "", "the scene's [model]",
          "a model kind (linear, linear-damped, simple, damped, double) with the scene's parameters, or a table of [model]'s keys "
          "over the scene's",
          "this curve's model",
          model_table().keys},
         method_key(), curve_tol_key(), step_key()};
}

std::pair<std::string, std::string> quantity_label(const std::string& q, bool double_model) {
    if (q == "phi") return {"<i>φ</i>", "rad"};
    if (q == "dphi") return {"<i>φ̇</i>", "rad/s"};
    if (q == "gamma") return {"<i>γ</i>", "rad"};
    if (q == "dgamma") return {"<i>γ̇</i>", "rad/s"};
    const std::string unit = double_model ? "J" : "1/s²";
    if (q == "energy") return {double_model ? "<i>E</i>" : "<i>H</i>", unit};
    if (q == "energy-above-minimum") return {double_model ? "<i>E</i> − <i>E</i><sub>min</sub>" : "<i>H</i> − <i>H</i><sub>min</sub>", unit};
    return {"|<i>E</i>(<i>t</i>) − <i>E</i>(0)| / |<i>E</i>(0)|", ""};  // the same in both languages
}

namespace {
sim::model curve_model(const table_reader& t, const sim::model& scene_model) {
    const auto* n = t.node("model");
    if (!n) return scene_model;
    if (n->is_table()) return read_model(*t.table("model", key_names(model_table().keys)), scene_model);
    sim::model m = scene_model;
    m.kind = *sim::parse_model_kind(t.choice("model", "simple", {"linear", "linear-damped", "simple", "damped", "double"}));
    if (!m.is_damped()) m.c = 0;
    return m;
}

}  // namespace

void parse_computed_curve(const table_reader& t, curve_spec& c, const sim::model& scene_model, std::vector<std::string>& warnings) {
    c.model = curve_model(t, scene_model);
    const sim::model& m = c.model;
    c.quantity = t.choice(quantity_key());
    if ((c.quantity == "gamma" || c.quantity == "dgamma") && !m.is_double())
        t.fail("quantity", fmt::format("'{}' is the lower arm's, which only the double model has; allowed for the {} model: phi, dphi, "
                                       "energy, energy-above-minimum{}",
                                       c.quantity, sim::to_string(m.kind), m.c > 0 ? "" : ", energy-error"));
    if (c.quantity == "energy-error" && m.c > 0)
        t.fail("quantity", fmt::format("the {} model loses energy by its damping (c = {:g} 1/s), so |E(t) − E(0)| / |E(0)| measures the "
                                       "damping, not the method's error; draw quantity = \"energy\", or use an undamped model",
                                       sim::to_string(m.kind), m.c));
    const auto* sn = t.node("start");
    const std::size_t want = m.is_double() ? 4 : 2;
    if (!sn || !sn->as_array() || sn->as_array()->size() != want)
        t.fail("start", m.is_double() ? "expected [phi0, dphi0, gamma0, dgamma0] for the double model"
                                      : fmt::format("expected [phi0, dphi0] for the {} model", sim::to_string(m.kind)));
    for (std::size_t k = 0; k < want; ++k) {
        const auto& e = *sn->as_array()->get(k);
        c.start[k] = t.quantity_of(e, "start", k % 2 == 0 ? quantity::angle : quantity::angular_velocity);
        if (std::fabs(c.start[k]) > 1e4) t.fail_at(e, "start", "each value at most 1e4 rad or rad/s in size");
        if (k % 2 == 0) warn_bare_turns(t, e, "start", warnings);
    }
    const std::string how = t.choice(method_key());
    c.how = *sim::parse_method(how);
    try {
        sim::require_applicable(c.how, {m.is_double(), m.c > 0, m.has_closed_form()});
    } catch (const value_error& e) {
        t.fail("method", fmt::format("'{}' does not apply to the curve's {} model; allowed: {}", how, sim::to_string(m.kind), e.allowed()));
    }
    c.tol = t.quantity(curve_tol_key());
    if (t.has("step")) {
        if (!sim::is_fixed_step(c.how)) t.fail("step", fmt::format("a fixed step needs method = \"rk4\" or \"symplectic\", not \"{}\"", how));
        c.step = t.quantity(step_key());
    }
    if (c.quantity == "energy-error") {
        const double e0 = sim::energy(m, c.start);
        if (!(std::fabs(e0) > 1e-12 * (std::fabs(e0) + 1)))
            t.fail("start", "E(0) = 0 at this start: the relative energy error |E(t) − E(0)| / |E(0)| is undefined there");
    }
}

namespace {

// Samples: at least four per pixel of the panel's width at the output's resolution, and 256 a
// period of the fastest swing (a kink-free sine at any zoom), up to 16 a pixel; a period
// shorter than that is drawn as a band either way.
std::size_t sample_count(const scene& sc, const panel_spec& p, const curve_spec& c, std::size_t curves, double span) {
    const double px = sc.width_pt * p.position[2] * sc.dpi / 72;
    const sim::model& m = c.model;
    const double w = 2 * std::numbers::pi / m.time_scale();
    const double fastest = std::max({w, std::fabs(c.start[1]), std::fabs(c.start[3])}) * (m.is_double() ? 2 : 1);
    const double periods = span * fastest / (2 * std::numbers::pi);
    const double n = std::max(4 * px, std::min(256 * periods, 16 * px));
    // At most 4e6 samples a panel: its states and points stay within about 200 MB.
    return std::size_t(std::clamp(n, 200.0, std::max(200.0, std::min(400000.0, 4e6 / double(curves)))));
}

}  // namespace

computed_curve compute_curve(const scene& sc, const panel_spec& p, const curve_spec& c, std::size_t curves, bool estimate, double t0, double t1) {
    const std::size_t n = sample_count(sc, p, c, curves, t1 - t0);
    std::vector<double> times(n);
    const bool log_x = p.x.scale == render::axis_scale::log;
    for (std::size_t i = 0; i < n; ++i) {
        const double f = double(i) / double(n - 1);
        times[i] = log_x ? t0 * std::pow(t1 / t0, f) : t0 + (t1 - t0) * f;
    }
    times.back() = t1;
    sim::integrate_options o;
    o.how = c.how;
    o.tol = c.tol;
    o.step = c.step;
    o.estimate_error = estimate;
    computed_curve out;
    out.tr = sim::simulate(c.model, {c.start[0], c.start[1], c.start[2], c.start[3]}, times, o);
    const double e0 = sim::energy(c.model, c.start);
    const bool log_y = p.y.scale == render::axis_scale::log;
    out.line.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& x = out.tr.x[i];
        double v = 0;
        if (c.quantity == "phi") v = x[0];
        else if (c.quantity == "dphi") v = x[1];
        else if (c.quantity == "gamma") v = x[2];
        else if (c.quantity == "dgamma") v = x[3];
        else if (c.quantity == "energy") v = sim::energy(c.model, x);
        else if (c.quantity == "energy-above-minimum") v = sim::energy_above_minimum(c.model, x);
        else v = std::fabs(sim::energy(c.model, x) - e0) / std::fabs(e0);
        // The error is 0 at t = 0 by its definition: a gap on a log axis, and no loss to warn of.
        if (c.quantity == "energy-error" && times[i] == 0 && log_y) v = std::numeric_limits<double>::quiet_NaN();
        out.line.push_back({times[i], v});
    }
    const auto& ce = out.tr.component_error;
    const std::size_t k = std::find(quantities.begin(), quantities.end(), c.quantity) - quantities.begin();
    // energy-above-minimum is the energy less a constant: the energy's error.
    out.error = k < 4 ? ce[k] : k < 6 ? out.tr.energy_error : out.tr.energy_error / std::fabs(e0);
    return out;
}

double curve_steps(const curve_spec& c, double t1) {
    {
        const auto how = sim::resolved_method(c.model, c.how, c.tol);
        if (how == sim::method::exact) return 0;
        if (sim::is_fixed_step(how)) {
            const double h = c.step > 0 ? c.step : sim::default_fixed_step(c.model, c.tol);
            return t1 / h;
        }
        const double w = 2 * std::numbers::pi / c.model.time_scale();
        return trajectory_steps(w, std::max(std::fabs(c.start[1]), std::fabs(c.start[3])), 1, t1, c.tol);
    }
}


quantity axis_quantity(const std::string& q) {
    if (q == "phi" || q == "gamma") return quantity::angle;
    if (q == "dphi" || q == "dgamma") return quantity::angular_velocity;
    return quantity::plain;
}

}  // namespace kyvadlo::scene::panels
