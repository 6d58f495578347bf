// The spectrum panel: the amplitudes of the harmonics of phi(t) for given starts.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {

struct spectrum_options : panel_options {
    std::vector<std::array<double, 4>> starts;  // (phi0, dphi0, 0, 0) or the double model's four
    double duration = 0;                       // s of motion a damped or double start is analysed over
    std::optional<sim::model_kind> model_kind; // the panel's model instead of the scene's
    bool linear_line = true;                   // the linear model's line at w / 2 pi ...
    render::stroke linear_stroke;              // ... its look (unset colour: the style's grey)
    std::string linear_label;                  // ... and legend (markup; empty: the default text)
};

}  // namespace kyvadlo::scene::panels
