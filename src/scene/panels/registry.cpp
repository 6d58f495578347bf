// The panel kinds. A new kind is one unit in this folder, its tests and two lines here (its
// declaration and its place in the list).
#include "scene/panels/panel_unit.hpp"

#include "scene/panels/annotations.hpp"
#include "scene/panels/common.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {
// Each kind's unit, defined in its own file in this folder (KIND.cpp).
const panel_unit& phase_portrait_unit();
const panel_unit& linearized_portrait_unit();
const panel_unit& period_curves_unit();
const panel_unit& period_errors_unit();
const panel_unit& energy_surface_unit();
const panel_unit& rig_simple_unit();
const panel_unit& rig_double_unit();
const panel_unit& mode_shape_unit();
const panel_unit& flip_map_unit();
const panel_unit& poincare_unit();
const panel_unit& lyapunov_energy_unit();
const panel_unit& lyapunov_convergence_unit();
const panel_unit& time_series_unit();
const panel_unit& data_unit();
const panel_unit& legend_unit();
const panel_unit& spectrum_unit();
const panel_unit& pendulum_unit();
const panel_unit& phase_point_unit();
const panel_unit& double_pendulum_unit();
const panel_unit& period_trace_unit();
const panel_unit& stroboscope_unit();
const panel_unit& bifurcation_unit();
const panel_unit& basins_unit();
const panel_unit& resonance_unit();
const panel_unit& stroboscope_trace_unit();
}  // namespace kyvadlo::scene::panels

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
        &stroboscope_unit(),
        &bifurcation_unit(),
        &basins_unit(),
        &resonance_unit(),
        &stroboscope_trace_unit(),
    };
    return units;
}

const panel_unit* find_panel_unit(std::string_view name) {
    for (const auto* u : panel_units())
        if (u->decl.name == name) return u;
    return nullptr;
}

const key_decl& declared_panel_key(std::string_view kind, std::string_view key) {
    if (const auto* u = find_panel_unit(kind))
        if (const auto* k = find_key(u->decl.keys, key)) return *k;
    throw std::logic_error(fmt::format("no key {} declared by the kind {}", key, kind));
}

std::vector<key_decl> axes_keys() { return {panels::legend_key(), panels::annotation_key()}; }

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
