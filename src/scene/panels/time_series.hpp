// The time-series panel: quantities of motions (angles, rates, energy, its relative error)
// against time, each curve a [[panel.curve]] with its own start, model and method.
#pragma once

#include "scene/panels/panel_unit.hpp"
#include "sim/integrate.hpp"

#include <string>
#include <vector>

namespace kyvadlo::scene::panels {

const panel_unit& time_series_unit();

// What a curve was computed with and how far its drawn quantity may be off.
struct series_curve_report {
    std::string quantity;
    std::string label;
    sim::method used = sim::method::automatic;
    double tol = 0, step = 0;
    std::size_t samples = 0;
    double error = 0;  // estimated largest error of the quantity, in its units
};
// Each curve of a time-series panel computed again with its error estimate on (kyvadlo bench scenes).
std::vector<series_curve_report> time_series_report(const scene& sc, const panel_spec& p);

}  // namespace kyvadlo::scene::panels
