// Teaching scene 9, the route to chaos: each caption that names a period (or chaos) says what
// the stroboscope of the scene's own motion shows while it is up, the drive turned in the
// scene's steps with the state carried across each.
#include "scene/panels/animation_panel.hpp"
#include "scene/panels/panel_unit.hpp"
#include "scene/panels/stroboscope_trace.hpp"
#include "scene/scene.hpp"
#include "sim/drive_steps.hpp"
#include "sim/driven.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <regex>
#include <set>
#include <span>
#include <string>

using namespace kyvadlo;

TEST_CASE("route to chaos: every caption's period is the period of the points shown under it") {
    scene::parse_options o;
    o.lang = "en";
    o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    const scene::scene sc = scene::parse_scene_file(std::string(KYVADLO_SOURCE_DIR) + "/scenes/teaching/09-route-to-chaos.toml", o);
    const scene::panels::stroboscope_trace_options* strobe = nullptr;
    for (const auto& p : sc.panels)
        if (p.unit->decl.name == "stroboscope-trace") strobe = &p.options<scene::panels::stroboscope_trace_options>();
    REQUIRE(strobe != nullptr);
    const sim::model& m = sc.model;
    const double period = 2.0 * std::numbers::pi / m.omega_drive;
    const double duration = double(sc.video.frames) * sc.video.fps_den / sc.video.fps_num;
    const long last = long(std::floor(scene::sim_time(sc.video.clock, duration) / period));
    // The motion the panels show: the same function, start and tolerance as the stroboscope-trace.
    const auto pts = sim::stepped_stroboscope(m, sc.drive_steps, {strobe->motions[0][0], strobe->motions[0][1]}, last,
                                              scene::panels::stepped_drive_tol);
    const std::regex claim_re("period (\\d+)|chaos");
    std::set<int> claims;
    for (const auto& t : sc.texts) {
        std::smatch what;
        if (!t.timed || !std::regex_search(t.item.markup, what, claim_re)) continue;
        const int claimed = what[1].matched ? std::stoi(what[1].str()) : 0;  // 0: chaos
        CAPTURE(t.item.markup);
        claims.insert(claimed);
        // The drive periods under the caption, all in one step and after its transient.
        const long n0 = long(std::ceil(scene::sim_time(sc.video.clock, t.at) / period - 1e-9));
        const long n1 = long(std::floor(scene::sim_time(sc.video.clock, t.until) / period + 1e-9));
        const std::size_t step = sim::step_in_period(sc.drive_steps, n0);
        CHECK(sim::step_in_period(sc.drive_steps, n1) == step);
        const long first = scene::panels::first_shown_period(sc, strobe->transient, step);
        CHECK(n0 >= first);
        const long end = step < sc.drive_steps.size() ? sc.drive_steps[step].period - 1 : last;
        REQUIRE(end - first + 1 >= 32);
        const std::span<const sim::state2> shown(pts.data() + first, std::size_t(end - first + 1));
        // Within 1e-4 rad and rad/s: far below a pixel (the y axis spans 4 rad/s on 600 pixels).
        const int found = sim::stroboscopic_period(shown, 16, 1e-4);
        CHECK(found == claimed);
        if (claimed > 1) CHECK(sim::return_distance(shown, claimed / 2) > 0.05);  // the points visibly apart
        if (claimed == 0) {
            // Chaos, not a long period: the largest Lyapunov exponent from the step's start is positive.
            sim::model here = m;
            here.drive = sim::drive_in_period(m, sc.drive_steps, n0);
            const long start = step == 0 ? 0 : sc.drive_steps[step - 1].period;
            const auto& x = pts[std::size_t(start)];
            const auto ly = sim::driven_lyapunov(here, {x[0], x[1]}, int(strobe->transient), 200, 1e-10);
            CHECK(ly.lambda > 0.05);
        }
    }
    CHECK(claims == std::set<int>{0, 1, 2, 4});
}
