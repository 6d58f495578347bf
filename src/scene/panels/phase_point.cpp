#include "scene/panels/phase_point.hpp"

#include "scene/panels/common.hpp"

namespace kyvadlo::scene::panels {

namespace {
void parse(const table_reader& r, panel_spec& p, const sim::model& m) {
    p.x = read_axis(r, "x", quantity::angle, p.x);
    p.y = read_axis(r, "y", quantity::angular_velocity, p.y);
    if (m.is_double()) r.fail("kind", "this panel needs a single-pendulum model");
    if (auto cl = r.table("cloud", {"phi", "v", "count"})) {
        const auto ph = cl->quantities("phi", quantity::angle), v = cl->quantities("v", quantity::angular_velocity);
        if (ph.size() != 2 || v.size() != 2 || !(ph[1] > ph[0]) || !(v[1] > v[0]))
            cl->fail("phi", "expected phi = [min, max] and v = [min, max]");
        p.cloud = {ph[0], ph[1], v[0], v[1]};
        p.cloud_count = int(cl->integer("count", 10000, 4, 200000));
    }
    read_motions(r, p, false, p.cloud_count > 0);
    p.trail = r.quantity("trail", quantity::time, 1.0, 0.0, 60.0);
    read_panel_model(r, p, m);
    p.separatrix = r.boolean("separatrix", p.model_kind.value_or(m.kind) == sim::model_kind::simple);
}
}  // namespace

const panel_unit& phase_point_unit() {
    static const key_decl cloud{"cloud", "table", "", "none", "", "a cloud of states, evenly spread over a rectangle, carried by the flow",
        {{"phi", "[min, max] of angles", "rad", "required", "min < max", "the cloud's φ range"},
                  {"v", "[min, max] of angular velocities", "rad/s", "required", "min < max", "the cloud's v range"},
                  {"count", "integer", "", "10000", "4 to 200000", "the cloud's states"}}};
    static const panel_unit u{panel_kind::phase_point, true,
        {"phase-point", "Animation: states moving along their level curves of H in the phase plane, with trails.",
         {x_phase_key(), y_phase_key(),
          {"starts", "array of [φ0, v0]", "rad, rad/s", "required unless cloud", "", "one moving point per start"}, trail_key(),
          {"separatrix", "boolean", "", "true when the shown model is simple", "", "the separatrix, dashed"}, panel_model_key(),
          cloud},
         "[video]\nsize = [320, 240]\nduration = \"1s\"\n\n[[panel]]\nkind = \"phase-point\"\nstarts = [[\"160deg\", 0]]\n"
         "trail = \"0.5s\"\nseparatrix = true\nmodel = \"simple\"\ncloud = { phi = [-1, 1], v = [-1, 1], count = 100 }\n"
         "x = { range = [\"-pi\", \"pi\"], ticks = \"pi\" }\ny = { range = [-7, 7] }\n",
         "img/01-large-amplitude.png"},
        parse};
    return u;
}

}  // namespace kyvadlo::scene::panels
