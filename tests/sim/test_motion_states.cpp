// An animation's motion states a chunk of frames at a time: the same bits as one integration
// (or the closed form) over all frames, old chunks forgotten, a failure reported at its frame.
#include "sim/exact_simple.hpp"
#include "sim/motion_states.hpp"
#include "sim/simulate.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace kyvadlo;

TEST_CASE("animation: motion states computed a chunk at a time are one integration's, bit for bit, and old ones are forgotten") {
    sim::model m;
    m.kind = sim::model_kind::damped;
    m.c = 0.3;
    std::vector<double> times;
    for (int k = 0; k < 200; ++k) times.push_back(k / 30.0);
    sim::integrate_options o;
    o.estimate_error = false;
    o.tol = 1e-11;
    std::vector<sim::motion> motions;
    for (double a : {0.5, 2.0, 3.0}) motions.push_back({m, {a, 0, 0, 0}, {}});
    // A budget of 24 states: chunks of 8 frames for 3 motions.
    sim::motion_states st(motions, times, o, 10, 2, 24);
    CHECK(st.chunk_frames() == 8);
    std::vector<std::vector<sim::state4>> whole;
    for (const auto& mo : motions) whole.push_back(sim::simulate(m, {mo.start[0], 0, 0, 0}, times, o).x);
    double worst = 0;
    for (long long k = 0; k < 200; ++k) {
        const auto w = st.get(std::max(0LL, k - 10), k);
        for (std::size_t i = 0; i < motions.size(); ++i) {
            worst = std::max(worst, std::fabs(w(i, k)[0] - whole[i][std::size_t(k)][0]));
            if (k >= 10) worst = std::max(worst, std::fabs(w(i, k - 10)[1] - whole[i][std::size_t(k - 10)][1]));
        }
    }
    CHECK(worst == 0.0);  // dopri5 continued from chunk to chunk: the same steps
    // Frame 0 is far behind the newest frame asked for: forgotten, and said so.
    CHECK_THROWS_AS(st.get(0, 199), std::logic_error);
    // A window gives only the frames it was asked for (chunks 24 .. 24 here), else says so.
    const auto last = st.get(199, 199);
    CHECK(last(1, 199)[0] == whole[1][199][0]);
    CHECK(last(1, 192)[0] == whole[1][192][0]);
    CHECK_THROWS_AS(last(1, 191), std::logic_error);
    CHECK_THROWS_AS(last(1, 150), std::logic_error);
    // The starts, as frame 0, for the background that needs a frame's layers but not its states.
    const auto starts = st.starts();
    CHECK(starts(1, 0)[0] == 2.0);
    CHECK(starts(2, 0)[0] == 3.0);
}

TEST_CASE("animation: a motion that cannot be integrated says why at the first frame asked for") {
    // The integrations are prepared by the states' own thread while the caller goes on: what
    // goes wrong there comes back through get().
    sim::model m;
    m.kind = sim::model_kind::damped;
    m.c = 0.3;
    m.l = -1;
    const std::vector<double> times{0.0, 0.1, 0.2};
    sim::integrate_options o;
    o.estimate_error = false;
    sim::motion_states st({{m, {0.5, 0, 0, 0}, {}}}, times, o, 0, 1);
    CHECK(st.starts()(0, 0)[0] == 0.5);
    CHECK_THROWS_WITH(st.get(0, 0), doctest::Contains("l"));
}

TEST_CASE("animation: an undamped pendulum's states, a chunk at a time, are the closed form over all frames, bit for bit, to within its truncation of the exact") {
    sim::model m;
    m.kind = sim::model_kind::simple;
    std::vector<double> times;
    for (int k = 0; k < 300; ++k) times.push_back(k / 60.0);  // rounded like a video's frame times
    sim::integrate_options o;
    o.estimate_error = false;
    std::vector<sim::motion> motions;
    // Libration at 10 and 170 degrees, a rotation, and one pendulum at rest.
    for (const auto& x0 : {sim::state4{0.17, 0, 0, 0}, sim::state4{2.97, 0, 0, 0}, sim::state4{0.2, 7.0, 0, 0}, sim::state4{0, 0, 0, 0}})
        motions.push_back({m, x0, {}});
    // Chunks of 8 frames: the sampler carries on across 38 of them.
    sim::motion_states st(motions, times, o, 10, 2, 32);
    REQUIRE(st.chunk_frames() == 8);
    // The same closed form over all the frames at once, its series cut where the animation cuts
    // it (the harmonics left out add up to a hundredth of the tolerance), and to rounding.
    std::vector<sim::trajectory> whole, exact;
    const long double h = static_cast<long double>(times[1]) - times[0];
    for (const auto& mo : motions) {
        const sim::simple_exact ex(m.g / m.l, mo.start[0], mo.start[1]);
        sim::simple_exact_samples samples(ex, h, 0.01 * o.tol);
        whole.push_back(sim::simulate_exact(m, samples, times));
        exact.push_back(sim::simulate(m, {mo.start[0], mo.start[1], 0, 0}, times, o));
        REQUIRE(exact.back().used == sim::method::exact);
    }
    std::vector<int> differ(motions.size(), 0);
    std::vector<double> off(motions.size(), 0.0);
    for (long long k = 0; k < 300; ++k) {
        const auto w = st.get(k, k);
        for (std::size_t i = 0; i < motions.size(); ++i) {
            const auto& x = whole[i].x[std::size_t(k)];
            if (w(i, k)[0] != x[0] || w(i, k)[1] != x[1]) ++differ[i];
            off[i] = std::max(off[i], std::fabs(w(i, k)[0] - exact[i].x[std::size_t(k)][0]));
        }
    }
    for (std::size_t i = 0; i < motions.size(); ++i) {
        CAPTURE(i);
        CHECK(differ[i] == 0);
        CHECK(off[i] <= 0.01 * o.tol + 1e-15);
    }
}

TEST_CASE("animation: an undamped pendulum through holds and changes of speed is its closed form from its start at every frame, each run of equal spacing stepped by its own sampler, a held frame the same state") {
    sim::model m;
    m.kind = sim::model_kind::simple;
    // A hold of 20 frames at 0, 40 frames at 1/60 s, 30 at 1/120 s, a hold of 10, 50 at 1/60 s.
    std::vector<double> times(20, 0.0);
    // The distinct times of each run of equal spacing.
    std::vector<double> first{0.0}, second, third;
    double t = 0;
    auto run = [&](std::vector<double>& r, int frames, double h) {
        const double t0 = t;
        for (int k = 1; k <= frames; ++k) r.push_back(t = t0 + k * h);
        times.insert(times.end(), r.end() - frames, r.end());
    };
    run(first, 40, 1 / 60.0);
    run(second, 30, 1 / 120.0);
    times.insert(times.end(), 10, t);
    run(third, 50, 1 / 60.0);
    sim::integrate_options o;
    o.estimate_error = false;
    const sim::state4 x0{2.5, 0.3, 0, 0};
    // Chunks of 8 frames: runs and holds start and end inside chunks and across them.
    sim::motion_states st({{m, x0, {}}}, times, o, 10, 1, 8);
    REQUIRE(st.chunk_frames() == 8);
    const sim::simple_exact ex(m.g / m.l, x0[0], x0[1]);
    std::vector<sim::state4> expected;
    for (const auto* rp : {&first, &second, &third}) {
        const auto& r = *rp;
        sim::simple_exact_samples samples(ex, static_cast<long double>(r[1]) - r[0], 0.01 * o.tol);
        const auto tr = sim::simulate_exact(m, samples, r);
        expected.insert(expected.end(), tr.x.begin(), tr.x.end());
    }
    const auto whole = sim::simulate(m, {x0[0], x0[1], 0, 0}, times, o);
    std::size_t next = 0, differ = 0;
    double off = 0;
    for (long long k = 0; k < static_cast<long long>(times.size()); ++k) {
        const auto x = st.get(k, k)(0, k);
        if (k > 0 && times[std::size_t(k)] == times[std::size_t(k - 1)]) {
            CHECK((x[0] == st.get(k - 1, k)(0, k - 1)[0] && x[1] == st.get(k - 1, k)(0, k - 1)[1]));
        } else {
            REQUIRE(next < expected.size());
            if (x[0] != expected[next][0] || x[1] != expected[next][1]) ++differ;
            ++next;
        }
        off = std::max(off, std::fabs(x[0] - whole.x[std::size_t(k)][0]));
    }
    CHECK(next == expected.size());
    CHECK(differ == 0);
    CHECK(off <= 0.01 * o.tol + 1e-14);
}
