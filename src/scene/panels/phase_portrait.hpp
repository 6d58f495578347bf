// The phase-portrait panel: level curves or trajectories in the phase plane.
#pragma once

#include "scene/panels/panel_unit.hpp"

namespace kyvadlo::scene::panels {

struct phase_portrait_options : panel_options {
    bool trajectories = false;              // false: level curves of the energy
    std::vector<double> levels;             // energy levels (1/s^2); empty: level_count even levels
    int level_count = 0;
    std::vector<std::array<double, 2>> starts;  // (phi0, dphi0) of trajectories
    double duration = 0;                    // s, of each trajectory without its own
    std::vector<double> durations;          // s, of each trajectory (as starts)
    bool separatrix = false;                // highlight H = w^2
    int arrows = 0;                         // arrows per curve
    std::string field;                      // none | quiver | streamlines: the vector field
    bool heatmap = false;                   // the energy as a heat map with a colour bar
    std::string heatmap_label;              // the colour bar's label
    bool level_labels = false;              // the level's value on each level curve
};

}  // namespace kyvadlo::scene::panels
