// Energy over 10^5 periods at phi0 = 170 deg: bounded for the symplectic method; the drift of
// rk4 (dissipative) and dopri5 shown and bounded as expected.
#include "core/error.hpp"
#include "helpers.hpp"
#include "sim/period.hpp"

#include <doctest/doctest.h>

#include <algorithm>

using namespace kyvadlo;
using namespace kyvadlo::test;
using sim::method;

namespace {

struct energy_record {
    double h0;
    std::vector<double> dh;  // H(t) - H0 at the samples
};

energy_record long_run(method how, double tol, double step) {
    const auto m = single(sim::model_kind::simple);
    const sim::initial_state s{170 * deg, 0.0};
    const double T = sim::period_exact(s.phi0, m.l, m.g);
    // 9974 samples: the sampling interval 10.027 T is not commensurate with the period, so the
    // samples visit every phase of the orbit.
    const auto tr = run(m, s, 1e5 * T, 9974, how, tol, step, false);
    energy_record r{sim::energy(m, tr.x[0]), {}};
    for (const auto& x : tr.x) r.dh.push_back(sim::energy(m, x) - r.h0);
    return r;
}

double max_abs(const std::vector<double>& v, std::size_t from, std::size_t to) {
    double e = 0;
    for (std::size_t i = from; i < to; ++i) e = std::fmax(e, std::fabs(v[i]));
    return e;
}

}  // namespace

TEST_CASE("long runs: symplectic energy error stays bounded over 10^5 periods") {
    const auto m = single(sim::model_kind::simple);
    const double T = sim::period_exact(170 * deg, m.l, m.g);
    const auto r = long_run(method::symplectic, 1e-10, T / 100);
    const double early = max_abs(r.dh, 0, 1000), late = max_abs(r.dh, 8974, 9974);
    MESSAGE("symplectic h = T/100: max |dH|/|H0| first 10^4 periods ", early / std::fabs(r.h0),
            ", last 10^4 periods ", late / std::fabs(r.h0));
    CHECK(late / std::fabs(r.h0) < 1e-3);
    CHECK(late < 2 * early);  // no secular growth
}

TEST_CASE("long runs: rk4 loses energy steadily (its known dissipation)") {
    const auto m = single(sim::model_kind::simple);
    const double T = sim::period_exact(170 * deg, m.l, m.g);
    const auto r = long_run(method::rk4, 1e-10, T / 100);
    // H falls monotonically (sampled every 10 periods) and ends far below H0.
    for (std::size_t i = 1; i < r.dh.size(); ++i) REQUIRE(r.dh[i] <= r.dh[i - 1] + 1e-12);
    const double h_end = r.h0 + r.dh.back();
    const double amp_end = std::acos(-h_end / (m.g / m.l));  // amplitude with this energy
    MESSAGE("rk4 h = T/100: amplitude after 10^5 periods ", amp_end / deg, " deg");
    CHECK(amp_end / deg > 40);
    CHECK(amp_end / deg < 120);
}

TEST_CASE("long runs: dopri5 energy drift grows secularly and stays within the tolerance budget") {
    const auto r = long_run(method::dopri5, 1e-10, 0);
    const double early = max_abs(r.dh, 0, 1000), late = max_abs(r.dh, 8974, 9974);
    MESSAGE("dopri5 tol 1e-10: max |dH|/|H0| first 10^4 periods ", early / std::fabs(r.h0),
            ", last 10^4 periods ", late / std::fabs(r.h0));
    CHECK(late > early);                        // a drift, not a bounded oscillation
    CHECK(late / std::fabs(r.h0) < 1e-3);       // but bounded by tolerance x steps
}
