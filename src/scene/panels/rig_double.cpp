#include "scene/panels/panel_unit.hpp"

#include "scene/panels/common.hpp"

namespace kyvadlo::scene::panels {

namespace {
const key_decl phi_key = number_key("phi", "angle", quantity::angle, 0.5, -3.2, 3.2, "the upper arm's angle");
const key_decl gamma_key = number_key("gamma", "angle", quantity::angle, 0.9, -3.2, 3.2, "the lower arm's angle");

void parse(const table_reader& r, panel_spec&, rig_options& own, const sim::model&) {
    own.phi = r.quantity(phi_key);
    own.gamma = r.quantity(gamma_key);
}

void build(const scene& sc, const panel_spec&, const rig_options& own, render::panel& out, render::figure&) {
    build_rig(sc, own, out, render::rig_layer::kind::double_pendulum);
}
}  // namespace

const panel_unit& rig_double_unit() {
    static const panel_unit u = make_unit(kind<rig_options>{
        .decl = {"rig-double", "The double pendulum drawn as a diagram (Figure 5.1): both arms, bobs and angles.",
         {phi_key, gamma_key},
         "[[panel]]\nkind = \"rig-double\"\nphi = \"30deg\"\ngamma = \"50deg\"\n", "../tests/references/fig-5-1.png"},
        .parse = parse, .build = build});
    return u;
}

}  // namespace kyvadlo::scene::panels
