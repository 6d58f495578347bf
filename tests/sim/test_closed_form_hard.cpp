// The closed form near the separatrix against stored 80-digit references
// (tests/sim/data/closed_form_hard.py writes them with mpmath): librations from 170 deg to the
// double just below pi, and motions launched from the bottom within a few ulps of the separatrix
// speed, sampled at 401 and 100 001 equally spaced times over 100 s.
#include "helpers.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

using namespace kyvadlo;

namespace {

struct reference_row {
    std::size_t i;
    double phi, v;
};

struct reference_case {
    double phi0 = 0, v0 = 0, w2 = 0, t_end = 0;
    std::vector<reference_row> rows;
};

// (case, n) -> its rows.
std::map<std::pair<std::string, std::size_t>, reference_case> read_references() {
    std::ifstream in(KYVADLO_SOURCE_DIR "/tests/sim/data/closed_form_hard.csv");
    REQUIRE(in.good());
    std::string line;
    std::getline(in, line);  // header
    std::map<std::pair<std::string, std::size_t>, reference_case> out;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::vector<std::string> f;
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        REQUIRE(f.size() == 10);
        auto& c = out[{f[0], std::stoul(f[5])}];
        c.phi0 = std::stod(f[1]);
        c.v0 = std::stod(f[2]);
        c.w2 = std::stod(f[3]);
        c.t_end = std::stod(f[4]);
        c.rows.push_back({std::stoul(f[6]), std::stod(f[8]), std::stod(f[9])});
    }
    return out;
}

}  // namespace

TEST_CASE("exact: near the separatrix every sample is its time's exact state, and the estimate covers the error") {
    const auto refs = read_references();
    CHECK(refs.size() == 24);
    for (const auto& [key, c] : refs) {
        CAPTURE(key.first);
        CAPTURE(key.second);
        const sim::model m = test::single(sim::model_kind::simple, 0.0, 1.0, c.w2);
        const auto own = test::run(m, {c.phi0, c.v0}, c.t_end, key.second, sim::method::exact, 1e-10, 0.0, false);
        double worst = 0, worst_v = 0;
        for (const auto& r : c.rows) {
            worst = std::max(worst, std::fabs(own.x[r.i][0] - r.phi));
            worst_v = std::max(worst_v, std::fabs(own.x[r.i][1] - r.v));
        }
        MESSAGE(key.first, " n=", key.second, ": error ", worst, " (rate ", worst_v, "), rounding estimate ",
                own.error_estimate);
        // The computation's own bound covers its error (the inputs taken as exact); the reported
        // estimate adds what the inputs' rounding may move, so it covers the error too.
        CHECK(worst <= own.error_estimate);
        CHECK(worst_v <= own.component_error[1]);
        if (key.second <= 401) {
            const auto full = test::run(m, {c.phi0, c.v0}, c.t_end, key.second, sim::method::exact);
            CHECK(full.input_error > 0);
            CHECK(full.error_estimate >= own.error_estimate + full.input_error);
        }
    }
}

TEST_CASE("exact: stepped samples are the direct evaluation's to rounding from 170 deg to the separatrix, over 1e4 periods") {
    // Librations with k' = 1e-1 ... 1e-16 and rotations as far above, at fine and coarse steps.
    for (const int j : {1, 2, 4, 6, 9, 12, 14, 16}) {
        for (const bool rotation : {false, true}) {
            const double kp = std::pow(10.0, -j), w2 = 9.8;
            // From rest at phi0 with cos(phi0/2) = k', or from the bottom at 2w sqrt(1 + k'^2).
            const double phi0 = rotation ? 0.0 : 2.0 * std::acos(kp);
            const double v0 = rotation ? 2.0 * std::sqrt(w2) * std::sqrt(1.0 + kp * kp) : 0.0;
            const sim::simple_exact ex(w2, phi0, v0);
            const double period = std::isfinite(ex.period()) ? ex.period() : 100.0;
            for (const auto& [periods, n] : {std::pair{3.0, std::size_t{401}}, std::pair{3.0, std::size_t{100001}},
                                             std::pair{1e4, std::size_t{20001}}}) {
                    CAPTURE(j);
                    CAPTURE(rotation);
                    CAPTURE(periods);
                    CAPTURE(n);
                    const double t_end = periods * period;
                    const auto d = test::stepped_vs_direct(ex, sim::sample_times(t_end, n));
                    // The direct evaluation's own rounding: a few ulps of the angle, and of the
                    // phase w t (long double) as it grows.
                    const double phase = std::sqrt(w2) * t_end * std::max(1.0, v0 / (2 * std::sqrt(w2)));
                    CHECK(d.worst <= 8 * std::numeric_limits<double>::epsilon() * d.scale +
                                       8 * double(std::numeric_limits<long double>::epsilon()) * phase);
                }
        }
    }
}
