#include "scene/panels/panel_unit.hpp"

#include "scene/panels/common.hpp"

namespace kyvadlo::scene::panels {

namespace {
const key_decl phi_key = number_key("phi", "angle", quantity::angle, 0.55, -3.2, 3.2, "the drawn angle");
const key_decl forces_key = boolean_key("forces", true, "draw the forces on the bob");

void parse(const table_reader& r, panel_spec&, rig_options& own, const sim::model&) {
    own.phi = r.quantity(phi_key);
    own.forces = r.boolean(forces_key);
}

void build(const scene& sc, const panel_spec&, const rig_options& own, render::panel& out, render::figure&) {
    build_rig(sc, own, out, render::rig_layer::kind::simple);
}
}  // namespace

const panel_unit& rig_simple_unit() {
    static const panel_unit u = make_unit(kind<rig_options>{
        .decl = {"rig-simple", "The single pendulum drawn as a diagram (Figure 2.1): arm, bob, the angle and the forces on the bob.",
         {phi_key, forces_key},
         "[[panel]]\nkind = \"rig-simple\"\nphi = \"30deg\"\nforces = true\n", "../tests/references/fig-2-1.png"},
        .parse = parse, .build = build});
    return u;
}

}  // namespace kyvadlo::scene::panels
