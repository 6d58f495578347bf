// What the period panels share: their parse, and each approximation of
// sim::period_approximations() drawn with one fixed look (colour, dash, marker) in every panel
// that shows it, so that it reads the same across figures and in black and white.
#pragma once

#include "render/figure.hpp"
#include "render/style.hpp"
#include "scene/scene.hpp"

#include <functional>
#include <string>
#include <vector>

namespace kyvadlo::scene {
class table_reader;
}

namespace kyvadlo::scene::panels {

// The period figures' own keys (period-curves, period-errors).
struct period_options : panel_options {
    std::vector<std::string> approximations;  // names from sim::period_approximations()
    bool exact = true;                        // period-curves: draw the exact T
    bool markers = false;                     // markers (circle, square, ...) on the approximations
};


// The look of approximation `name`: colour and dash from the style's palette and dash cycle at
// indices fixed by its place in sim::period_approximations(), never the exact period's
// (index 0, solid); with the thesis style no two approximations share colour and dash, and
// its five non-solid dashes with the four markers tell them apart in black and white.
struct approximation_look {
    render::stroke s;
    render::marker_kind marker = render::marker_kind::circle;
    int index = 0;  // in sim::period_approximations()
};
approximation_look look_of(const std::string& name, const render::style& st);

// period-curves and period-errors: the axes (y in `yq`), legend, approximations, markers, and
// that amplitudes lie in [0, 180 deg) on the simple model.
void read_period_panel(const table_reader& r, panel_spec& p, period_options& own, const sim::model& m, kyvadlo::quantity yq);

// One line layer per approximation of o.approximations: value(ratio, a) at each amplitude of
// `amp`, with its look, legend entry and (with `markers`) its markers.
void add_approximation_curves(const scene& sc, const period_options& o, const std::vector<double>& amp,
                              const std::function<double(double (*ratio)(double), double a)>& value, render::panel& out);

}  // namespace kyvadlo::scene::panels
