#include "scene/panels/rig_double.hpp"

#include "scene/panels/common.hpp"

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model&) {
    auto& own = p.set_options<rig_options>();
    own.phi = r.quantity("phi", quantity::angle, 0.5, -3.2, 3.2);
    own.gamma = r.quantity("gamma", quantity::angle, 0.9, -3.2, 3.2);
}

void build(const scene& sc, const panel_spec& p, render::panel& out, render::figure&) {
    build_rig(sc, p.options<rig_options>(), out, render::rig_layer::kind::double_pendulum);
}
}  // namespace

const panel_unit& rig_double_unit() {
    static const panel_unit u{false,
        {"rig-double", "The double pendulum drawn as a diagram (Figure 5.1): both arms, bobs and angles.",
         {{"phi", "angle", "rad", "0.5 rad", "-3.2 to 3.2 rad", "the upper arm's angle"},
          {"gamma", "angle", "rad", "0.9 rad", "-3.2 to 3.2 rad", "the lower arm's angle"}},
         "[[panel]]\nkind = \"rig-double\"\nphi = \"30deg\"\ngamma = \"50deg\"\n", "../tests/references/fig-5-1.png"},
        parse, build};
    return u;
}

}  // namespace kyvadlo::scene::panels
