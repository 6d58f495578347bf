#include "scene/panels/panel_unit.hpp"
#include "scene/panels/rig_fit.hpp"

#include "render/ticks.hpp"
#include "scene/panels/common.hpp"
#include "sim/normal_modes.hpp"

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
struct double_pendulum_options : motion_options {
    std::string mode = "in-phase";  // without starts: the normal mode started along ...
    double phi = 0.6;               // ... at this amplitude of the upper arm, rad
};


const key_decl& fan_key() {
    static const key_decl fan{"fan", "table", "", "none", "", "copies of the first start whose φ0 differ by spread each, coloured by index",
        {integer_key("count", 100, 2, 5000, "the copies"),
         number_key("spread", "angle", quantity::angle, 1e-6, 1e-15, 1, "the difference of neighbouring copies' φ0")}};
    return fan;
}

const key_decl& mode_key() {
    static const key_decl mode{"mode", "table", "", "none", "", "start along a normal mode instead of from starts",
        {choice_key("shape", "in-phase", {"in-phase", "anti-phase"}, "which normal mode"),
         number_key("amplitude", "angle", quantity::angle, 0.1, 1e-6, 0.5, "the upper arm's amplitude")}};
    return mode;
}

void parse(const table_reader& r, panel_spec&, double_pendulum_options& own, const sim::model& m) {
    if (!m.is_double()) r.fail("kind", "double-pendulum panels need the double model");
    if (auto md = r.table("mode", key_names(mode_key().keys))) {
        own.mode = md->choice(*find_key(mode_key().keys, "shape"));
        own.phi = md->quantity(*find_key(mode_key().keys, "amplitude"));
    }
    own.motions = read_motions(r, true, r.has("mode"));
    own.trail = r.quantity(trail_key());
    own.trail_width = r.quantity(trail_width_key(), 0.0);
    if (auto fan = r.table("fan", key_names(fan_key().keys))) {
        if (own.motions.empty()) r.fail("fan", "a fan needs a first start in starts");
        own.fan_count = int(fan->integer(*find_key(fan_key().keys, "count")));
        own.fan_spread = fan->quantity(*find_key(fan_key().keys, "spread"));
    }
    read_bob_colors(r, own);
}

// Without starts, a normal mode at small amplitude: the start along its exact shape, from rest.
// A fan: copies of the first start.
void plan(const scene& sc, const std::vector<double>&, panel_plan& pp, const double_pendulum_options& own, std::vector<sim::motion>& motions) {
    std::vector<std::array<double, 4>> starts = own.motions;
    if (starts.empty()) {
        const auto md = sim::normal_modes(pp.m);
        const auto& mode = own.mode == "anti-phase" ? md.anti_phase : md.in_phase;
        starts.push_back({own.phi, 0, own.phi * mode.shape, 0});
        pp.note = render::figure_number(fmt::format("{} = {:.4f} s (<i>T</i><sub>{}</sub> Pook = {:.4f} s)", "<i>T</i>", mode.period,
                                                    own.mode == "anti-phase" ? 2 : 1, own.mode == "anti-phase" ? md.t2_pook : md.t1_pook),
                                        render::decimal_of(sc.style));
    }
    if (own.fan_count > 0) {
        starts.clear();
        for (int i = 0; i < own.fan_count; ++i) {
            auto s0 = own.motions.front();
            s0[0] += i * own.fan_spread;
            starts.push_back(s0);
        }
    }
    add_motions(pp, starts, motions);
}

}  // namespace

const panel_unit& double_pendulum_unit() {
    static const panel_unit u = make_unit(kind<double_pendulum_options>{
        .animated = true,
        .decl = {"double-pendulum", "Animation: double pendulums swinging, with fading trails of both bobs.",
         {{"starts", "array of [φ0, φ̇0, γ0, γ̇0]", "rad, rad/s", "required unless mode", "", "one double pendulum per start"},
          trail_key(), trail_width_key(), fan_key(), mode_key(), bob_colors_key()},
         "[model]\nkind = \"double\"\n\n[video]\nsize = [320, 240]\nduration = \"1s\"\n\n[[panel]]\nkind = \"double-pendulum\"\n"
         "starts = [[\"120deg\", 0, \"120deg\", 0]]\ntrail = \"0.5s\"\nfan = { count = 10, spread = 1e-6 }\n\n"
         "[[panel]]\nkind = \"double-pendulum\"\nposition = [0.5, 0, 0.5, 1]\nmode = { shape = \"anti-phase\", amplitude = \"5deg\" }\n",
         "../tests/references/05-chaos-fan.frame-000300.png"},
        .parse = parse, .steps = motion_steps, .pixels_per_radian = bob_pixels_per_radian, .plan = plan, .draw_frame = draw_pendulums, .keeps_trail = always, .fit = fit_rig_area, .reach = widen_rig_box});
    return u;
}

}  // namespace kyvadlo::scene::panels
