// The double pendulum's chaos: Lyapunov exponents, flip map, Poincare sections.
#include "helpers.hpp"
#include "sim/flip_map.hpp"
#include "sim/lyapunov.hpp"
#include "sim/poincare.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <vector>

using namespace kyvadlo;
using namespace kyvadlo::test;

TEST_CASE("lyapunov: a regular orbit's exponent tends to zero") {
    const auto m = double_pendulum();
    const sim::initial_state s{5 * deg, 0, 5 * deg, 0};
    // The finite-time estimate of a regular orbit fluctuates about zero with an amplitude that
    // decays like ln(t)/t.
    sim::lyapunov_options o;
    o.t_end = 50;
    const double early = std::fabs(sim::largest_lyapunov(m, s, o).lambda_max);
    o.t_end = 800;
    const double late = std::fabs(sim::largest_lyapunov(m, s, o).lambda_max);
    MESSAGE("regular orbit: |lambda| after 50 s ", early, ", after 800 s ", late);
    CHECK(early < 0.1);
    CHECK(late < 0.005);
    CHECK(late < early);
}

TEST_CASE("lyapunov: a chaotic orbit's exponent is reproducible and both methods agree") {
    const auto m = double_pendulum();
    const sim::initial_state s{120 * deg, 0, 120 * deg, 0};
    sim::lyapunov_options o;
    o.t_end = 1000;
    const double a = sim::largest_lyapunov(m, s, o).lambda_max;
    CHECK(sim::largest_lyapunov(m, s, o).lambda_max == a);  // bit for bit
    o.how = sim::lyapunov_method::two_trajectories;
    const double b = sim::largest_lyapunov(m, s, o).lambda_max;
    MESSAGE("variational ", a, " 1/s, two trajectories ", b, " 1/s");
    CHECK(a > 1.0);
    // Finite-time estimates of one orbit: they wander by a few per cent with the horizon (and
    // with the equations' rounding, which chaos amplifies). 8 % apart at most, relative.
    CHECK(b == doctest::Approx(a).epsilon(0.08).scale(0));
}

TEST_CASE("lyapunov: the uncertainty is the spread of runs it did not make, and small for a regular orbit") {
    const auto m = double_pendulum();
    const sim::initial_state chaotic{120 * deg, 0, 120 * deg, 0};
    sim::lyapunov_options o;
    const auto e = sim::largest_lyapunov_with_uncertainty(m, chaotic, o);
    REQUIRE(e.companions.size() == 3);
    CHECK(e.companion_tol == 1e-8);
    CHECK(e.main.lambda_max == sim::largest_lyapunov(m, chaotic, o).lambda_max);
    double spread = 0;
    for (double c : e.companions) spread = std::max(spread, std::fabs(c - e.main.lambda_max));
    CHECK(e.companion_spread == spread);
    CHECK(e.batches == 10);
    CHECK(e.uncertainty == std::max(spread, e.batch_error));
    // Twelve runs it never made, at other tolerances and from other starts within 2e-6 rad:
    // their standard deviation is the uncertainty's size (a standard uncertainty, estimated from
    // few samples: within a factor of 2 above, 3 below), and their mean within 3 uncertainties.
    std::vector<double> others;
    for (int i = 0; i < 12; ++i) {
        sim::lyapunov_options other = o;
        other.tol = std::array{1e-9, 1e-11, 1e-12}[std::size_t(i % 3)];
        others.push_back(sim::largest_lyapunov(m, {120 * deg + i * 1.7e-7, 0, 120 * deg - i * 1.1e-7, 0}, other).lambda_max);
    }
    double mean = 0, var = 0;
    for (double x : others) mean += x / double(others.size());
    for (double x : others) var += (x - mean) * (x - mean) / double(others.size() - 1);
    const double sd = std::sqrt(var);
    MESSAGE("lambda ", e.main.lambda_max, " +- ", e.uncertainty, "; twelve other runs: mean ", mean, ", standard deviation ", sd);
    CHECK(sd <= 2 * e.uncertainty);
    CHECK(sd >= e.uncertainty / 3);
    CHECK(std::fabs(mean - e.main.lambda_max) <= 3 * e.uncertainty);
    CHECK(e.main.lambda_max > 5 * e.uncertainty);  // clearly chaotic
    // A regular orbit: the companions agree to a few digits, but the batches' spread says the
    // exponent itself is consistent with 0, as it is (the finite-time estimate decays like ln(t)/t).
    const auto r = sim::largest_lyapunov_with_uncertainty(m, {5 * deg, 0, 5 * deg, 0}, o);
    CHECK(r.companion_spread < 1e-5);
    CHECK(r.uncertainty > std::fabs(r.main.lambda_max));
    // At the loosest tolerance the companions run at a tighter one.
    CHECK(sim::lyapunov_companion_tol(1e-3) == doctest::Approx(1e-5));
    CHECK(sim::lyapunov_companion_tol(1e-10) == doctest::Approx(1e-8));
}

TEST_CASE("lyapunov: the predictability horizon") {
    CHECK(sim::predictability_horizon(2.0, 1e-10, 1e-2) == doctest::Approx(std::log(1e8) / 2));
    CHECK(std::isinf(sim::predictability_horizon(0.0, 1e-10, 1e-2)));
    CHECK_THROWS_AS(sim::largest_lyapunov(single(sim::model_kind::simple), {1, 0}, {}), usage_error);
}

TEST_CASE("flip map: the symmetry (phi0, gamma0) -> (-phi0, -gamma0) holds to the bit, and the map is its cells") {
    const auto m = double_pendulum(1.0, 1.0, 1.0, 1.0);
    for (const int n : {24, 25}) {
        CAPTURE(n);
        const auto fm = sim::compute_flip_map(m, n, 30.0, 1e-8, 2);
        int flipped = 0;
        std::size_t needed = 0;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                CAPTURE(i);
                CAPTURE(j);
                const double p0 = sim::flip_map_angle(n, i), g0 = sim::flip_map_angle(n, j);
                REQUIRE(sim::flip_map_angle(n, n - 1 - i) == -p0);
                // Each cell, whether integrated or mirrored, is its own start's flip time, and the
                // start across the centre integrated on its own gives the same bits.
                const double t = fm.t_flip[std::size_t(j) * n + i];
                REQUIRE(t == sim::flip_time(m, p0, g0, 30.0, 1e-8));
                REQUIRE(t == sim::flip_time(m, -p0, -g0, 30.0, 1e-8));
                flipped += t > 0;
                needed += !sim::flip_impossible(m, p0, g0);
            }
        CHECK(flipped > n * n / 4);
        CHECK(fm.integrated + fm.mirrored == needed);
        CHECK(fm.integrated <= needed / 2 + std::size_t(n));
        // The same map on one thread: identical; a band of rows whose mirror lies outside it:
        // the same rows.
        CHECK(sim::compute_flip_map(m, n, 30.0, 1e-8, 1).t_flip == fm.t_flip);
        const auto band = sim::compute_flip_map(m, n, 30.0, 1e-8, 2, 3, n / 2 + 2);
        for (int j = 3; j < n / 2 + 2; ++j)
            for (int i = 0; i < n; ++i) REQUIRE(band.t_flip[std::size_t(j) * n + i] == fm.t_flip[std::size_t(j) * n + i]);
    }
}

TEST_CASE("flip map: no start in the energy-forbidden region ever flips") {
    // Integrated anyway, for 200 s, right up to the boundary 2 cos phi0 + cos gamma0 = 1.
    const auto m = double_pendulum();
    int tested = 0;
    for (double p0 = -170 * deg; p0 <= 170 * deg; p0 += 17 * deg)
        for (double g0 = -170 * deg; g0 <= 170 * deg; g0 += 17 * deg) {
            if (!sim::flip_impossible(m, p0, g0)) continue;
            CHECK(2 * std::cos(p0) + std::cos(g0) > 1);  // the criterion for equal masses and lengths
            const auto tr = run(m, {p0, 0, g0, 0}, 200.0, 20001, sim::method::dopri5, 1e-9, 0.0, false);
            for (const auto& x : tr.x) REQUIRE(std::max(std::fabs(x[0]), std::fabs(x[2])) < pi);
            ++tested;
        }
    CHECK(tested > 40);
}

TEST_CASE("poincare: section points lie where the energy allows") {
    const auto m = double_pendulum();
    const double energy = -25;
    sim::initial_state s;
    REQUIRE(sim::section_start(m, energy, 0.3, s));
    CHECK(sim::energy(m, {s.phi0, s.dphi0, s.gamma0, s.dgamma0}) == doctest::Approx(energy).epsilon(1e-12));
    const auto pts = sim::poincare_section(m, s, 200.0, 1e-10);
    CHECK(pts.size() > 50);
    for (const auto& p : pts) {
        // On the section phi = 0: V(0, gamma) <= E.
        REQUIRE(-(m.m1 + m.m2) * m.g * m.l1 - m.m2 * m.g * m.l2 * std::cos(p[0]) <= energy + 1e-6);
    }
    CHECK_FALSE(sim::section_start(m, -40, 0.0, s));  // below the minimum energy -29.4 J
}
