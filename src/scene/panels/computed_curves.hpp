// [[panel.curve]] tables that compute a quantity of a motion (quantity, start, model, method):
// the time-series kind's curves, and a data panel's beside its files' curves.
#pragma once

#include "scene/keys.hpp"
#include "scene/panels/curve_panel.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"
#include "sim/integrate.hpp"
#include "sim/simulate.hpp"

#include <string>
#include <utility>
#include <vector>

namespace kyvadlo::scene::panels {

// quantity, start, model, method, tol, step.
std::vector<key_decl> computed_curve_keys();
// Reads those keys of `t` into c (its model over the scene's `scene_model`); warnings (a start
// in bare turns) are appended to `warnings`.
void parse_computed_curve(const table_reader& t, curve_spec& c, const sim::model& scene_model, std::vector<std::string>& warnings);
// The default axis label of quantity q: its symbol and its unit (unit_label.hpp).
std::pair<std::string, std::string> quantity_label(const std::string& q, bool double_model);
// The units an axis of quantity q is written in: angle, angular velocity or plain numbers.
quantity axis_quantity(const std::string& q);

struct computed_curve {
    render::polyline line;  // (t, quantity)
    sim::trajectory tr;
    double error = 0;       // the quantity's estimated error (with `estimate`)
};
// Curve c from t0 to t1 (s; evenly spaced, or by ratios on a log x axis of p), sampled for the
// panel's width; `curves`: the panel's, which share its samples' budget.
computed_curve compute_curve(const scene& sc, const panel_spec& p, const curve_spec& c, std::size_t curves, bool estimate, double t0,
                             double t1);
// About how many integration steps curve c takes to t1 (s); 0 for a closed form.
double curve_steps(const curve_spec& c, double t1);

}  // namespace kyvadlo::scene::panels
