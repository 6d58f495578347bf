#include "scene/panels/panel_unit.hpp"
#include "scene/panels/rig_fit.hpp"

#include "scene/panels/common.hpp"
#include "sim/exact_simple.hpp"

#include <algorithm>

namespace kyvadlo::scene::panels {

namespace {
struct pendulum_options : motion_options {
    std::array<double, 2> sweep{0, 0};  // amplitudes swept over the video, rad ([0, 0]: none)
};

void parse(const table_reader& r, panel_spec&, pendulum_options& own, const sim::model& m) {
    if (m.is_double()) r.fail("kind", "this panel needs a single-pendulum model");
    if (r.has("sweep")) {
        own.sweep = read_sweep(r);
        if (m.kind != sim::model_kind::simple) r.fail("sweep", "an amplitude sweep needs the simple model");
    }
    own.motions = read_motions(r, false, r.has("sweep"));
    own.trail = r.quantity(trail_key());
    own.trail_width = r.quantity(trail_width_key(), 0.0);
    own.model_kind = read_panel_model(r, m);
    read_bob_colors(r, own);
}

// With a sweep, the amplitude sweeps over the video: at frame k the exact solution released from
// rest at a_k, at time t_k (not one trajectory: a sequence of swings, one a frame).
void plan(const scene& sc, const std::vector<double>& times, panel_plan& pp, const pendulum_options& own, std::vector<sim::motion>& motions) {
    if (own.sweep[1] > 0) {
        const double n = double(std::max<std::size_t>(1, times.size() - 1));
        const double w2 = pp.m.g / pp.m.l, a0 = own.sweep[0], a1 = own.sweep[1];
        const std::vector<double>* ts = &times;
        sim::motion mo;
        mo.at_frame = [=](long long k) {
            const double a = a0 + (a1 - a0) * double(k) / n;
            const auto x = sim::simple_exact(w2, a, 0.0).at((*ts)[std::size_t(k)]);
            return sim::state4{x[0], x[1], 0, 0};
        };
        motions.push_back(std::move(mo));
    }
    add_motions(sc, times, pp, own.motions, motions);
}

}  // namespace

const panel_unit& pendulum_unit() {
    static const panel_unit u = make_unit(kind<pendulum_options>{
        .animated = true,
        .also_driven = true,
        .decl = {"pendulum", "Animation: single pendulums swinging at a fixed scale, each with a fading trail of its bob.",
         {{"starts", "array of [φ0, v0]", "rad, rad/s", "required unless sweep", "", "one pendulum per start"}, trail_key(), trail_width_key(),
          panel_model_key(), bob_colors_key(),
          sweep_key("none", "0 < from < to < 180°; simple model",
                    "the amplitude swept over the video (the pendulum swings at the current amplitude)")},
         "[video]\nsize = [320, 240]\nduration = \"1s\"\n\n[[panel]]\nkind = \"pendulum\"\nstarts = [[\"160deg\", 0], [\"30deg\", 0]]\n"
         "trail = \"0.5s\"\nmodel = \"simple\"\n",
         "img/01-large-amplitude.png"},
        .parse = parse, .steps = motion_steps, .pixels_per_radian = bob_pixels_per_radian, .plan = plan, .draw_frame = draw_pendulums, .keeps_trail = always, .fit = fit_rig_area, .reach = widen_rig_box});
    return u;
}

}  // namespace kyvadlo::scene::panels
