#include "scene/panels/rig_simple.hpp"

#include "scene/panels/common.hpp"

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model&) {
    auto& own = p.set_options<rig_options>();
    own.phi = r.quantity("phi", quantity::angle, 0.55, -3.2, 3.2);
    own.forces = r.boolean("forces", true);
}

void build(const scene& sc, const panel_spec& p, render::panel& out, render::figure&) {
    build_rig(sc, p.options<rig_options>(), out, render::rig_layer::kind::simple);
}
}  // namespace

const panel_unit& rig_simple_unit() {
    static const panel_unit u{false,
        {"rig-simple", "The single pendulum drawn as a diagram (Figure 2.1): arm, bob, the angle and the forces on the bob.",
         {{"phi", "angle", "rad", "0.55 rad", "-3.2 to 3.2 rad", "the drawn angle"},
          {"forces", "boolean", "", "true", "", "draw the forces on the bob"}},
         "[[panel]]\nkind = \"rig-simple\"\nphi = \"30deg\"\nforces = true\n", "../tests/references/fig-2-1.png"},
        parse, build};
    return u;
}

}  // namespace kyvadlo::scene::panels
