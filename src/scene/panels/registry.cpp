// The panel kinds. A new kind is one unit in this folder, its tests and one line here.
#include "scene/panels/panel_unit.hpp"

#include "scene/panels/data.hpp"
#include "scene/panels/double_pendulum.hpp"
#include "scene/panels/energy_surface.hpp"
#include "scene/panels/flip_map.hpp"
#include "scene/panels/legend.hpp"
#include "scene/panels/linearized_portrait.hpp"
#include "scene/panels/lyapunov_convergence.hpp"
#include "scene/panels/lyapunov_energy.hpp"
#include "scene/panels/mode_shape.hpp"
#include "scene/panels/pendulum.hpp"
#include "scene/panels/period_curves.hpp"
#include "scene/panels/period_errors.hpp"
#include "scene/panels/period_trace.hpp"
#include "scene/panels/phase_point.hpp"
#include "scene/panels/phase_portrait.hpp"
#include "scene/panels/poincare.hpp"
#include "scene/panels/rig_double.hpp"
#include "scene/panels/rig_simple.hpp"
#include "scene/panels/time_series.hpp"
#include "scene/panels/spectrum.hpp"

#include <stdexcept>

namespace kyvadlo::scene {

const std::vector<const panel_unit*>& panel_units() {
    using namespace panels;
    static const std::vector<const panel_unit*> units{
        &phase_portrait_unit(),
        &linearized_portrait_unit(),
        &period_curves_unit(),
        &period_errors_unit(),
        &energy_surface_unit(),
        &rig_simple_unit(),
        &rig_double_unit(),
        &mode_shape_unit(),
        &flip_map_unit(),
        &poincare_unit(),
        &lyapunov_energy_unit(),
        &lyapunov_convergence_unit(),
        &time_series_unit(),
        &data_unit(),
        &legend_unit(),
        &spectrum_unit(),
        &pendulum_unit(),
        &phase_point_unit(),
        &double_pendulum_unit(),
        &period_trace_unit(),
    };
    return units;
}

const panel_unit* find_panel_unit(std::string_view name) {
    for (const auto* u : panel_units())
        if (u->decl.name == name) return u;
    return nullptr;
}

const std::vector<key_decl>& common_panel_keys() {
    static const std::vector<key_decl> keys{
        {"kind", "string", "", "required", "the panel kinds (kyvadlo explain)", "what the panel shows"},
        {"position", "[left, top, width, height] of numbers", "", "[0, 0, 1, 1]", "fractions of the page, inside [0, 1]",
         "the panel's place on the page"},
        {"title", "text", "", "\"\"", "Pango markup", "the panel's title"},
    };
    return keys;
}

}  // namespace kyvadlo::scene
