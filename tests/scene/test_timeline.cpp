// The video clock: simulation time against video time for a speed, running segments and holds,
// checked against values worked out by hand.
#include "scene/timeline.hpp"

#include <doctest/doctest.h>

using kyvadlo::scene::segment_start;
using kyvadlo::scene::sim_time;
using kyvadlo::scene::speed_at;
using kyvadlo::scene::timeline;

TEST_CASE("timeline: without segments, simulation time is video time times the speed") {
    const timeline one;
    CHECK(sim_time(one, 0) == 0);
    CHECK(sim_time(one, 2.5) == 2.5);
    CHECK(speed_at(one, 1) == 1);
    timeline slow;
    slow.speed = 0.25;
    CHECK(sim_time(slow, 4) == 1);
    CHECK(speed_at(slow, 4) == 0.25);
    // Exactly the times of a four times faster frame rate: k / 30 * 0.25 == k / 120, bit for bit.
    for (int k = 0; k < 1000; ++k) CHECK(sim_time(slow, double(k) / 30) == double(k) / 120);
}

TEST_CASE("timeline: running segments, a hold, and the speed after the last") {
    // 0-2 s of simulation at speed 1 (2 s of video), a 1 s still, 2-3 s at 0.25 (4 s of video),
    // then speed 2.
    timeline tl;
    tl.speed = 2;
    tl.segments = {{2, 1, 0}, {0, 1, 1}, {3, 0.25, 0}};
    CHECK(segment_start(tl, 0) == 0);
    CHECK(segment_start(tl, 1) == doctest::Approx(2));
    CHECK(segment_start(tl, 2) == doctest::Approx(3));
    CHECK(segment_start(tl, 3) == doctest::Approx(7));
    CHECK(sim_time(tl, 1) == doctest::Approx(1));
    CHECK(speed_at(tl, 1) == 1);
    CHECK(sim_time(tl, 2) == doctest::Approx(2));  // the hold's first moment
    CHECK(sim_time(tl, 2.7) == doctest::Approx(2));
    CHECK(speed_at(tl, 2.7) == 0);
    CHECK(sim_time(tl, 3) == doctest::Approx(2));  // the slow segment starts where the hold stood
    CHECK(sim_time(tl, 5) == doctest::Approx(2.5));
    CHECK(speed_at(tl, 5) == 0.25);
    CHECK(sim_time(tl, 7) == doctest::Approx(3));
    CHECK(sim_time(tl, 8) == doctest::Approx(5));
    CHECK(speed_at(tl, 8) == 2);
    // Never decreasing, and continuous: no jump larger than the fastest speed allows.
    double last = 0;
    for (int i = 1; i <= 1000; ++i) {
        const double t = sim_time(tl, i * 0.01);
        CHECK(t >= last);
        CHECK(t - last <= 2 * 0.01 + 1e-12);
        last = t;
    }
}

TEST_CASE("timeline: a hold first stills the start") {
    timeline tl;
    tl.segments = {{0, 1, 1.5}};
    CHECK(sim_time(tl, 0) == 0);
    CHECK(sim_time(tl, 1.49) == 0);
    CHECK(speed_at(tl, 1.49) == 0);
    CHECK(sim_time(tl, 2) == doctest::Approx(0.5));
}
