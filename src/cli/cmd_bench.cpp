// kyvadlo bench sim: for each model and method, the largest error against the exact solution
// (or the long-double reference) and the time per trajectory. A benchmark, not a test.
#include "cli/commands.hpp"
#include "sim/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

struct bench_case {
    std::string name;
    sim::model m;
    sim::initial_state s;
    double periods;  // duration in units of the model's time scale
};

struct bench_method {
    sim::method how;
    double tol;       // adaptive
    double steps_per_period;  // fixed
};

std::vector<bench_case> cases() {
    constexpr double deg = std::numbers::pi / 180.0;
    std::vector<bench_case> c;
    sim::model simple;
    simple.kind = sim::model_kind::simple;
    c.push_back({"simple 90deg", simple, {90 * deg, 0, 0, 0}, 10});
    c.push_back({"simple 179.99deg", simple, {179.99 * deg, 0, 0, 0}, 10});
    c.push_back({"simple rotation", simple, {0, 2.5 * simple.omega(), 0, 0}, 10});
    sim::model ld;
    ld.kind = sim::model_kind::linear_damped;
    ld.c = 0.5 * ld.omega();
    c.push_back({"linear-damped c=0.5w", ld, {1.0, 0, 0, 0}, 10});
    sim::model d;
    d.kind = sim::model_kind::damped;
    d.c = 0.5 * d.omega();
    c.push_back({"damped c=0.5w 170deg", d, {170 * deg, 0, 0, 0}, 10});
    sim::model dp;
    dp.kind = sim::model_kind::double_pendulum;
    c.push_back({"double 5deg (regular)", dp, {5 * deg, 0, 5 * deg, 0}, 10});
    c.push_back({"double 120deg (chaotic), 2 s", dp, {120 * deg, 0, -30 * deg, 0}, 2.0 / dp.time_scale()});
    return c;
}

std::vector<bench_method> methods() {
    std::vector<bench_method> m;
    m.push_back({sim::method::exact, 0, 0});
    for (double tol : {1e-6, 1e-9, 1e-12}) {
        m.push_back({sim::method::dopri5, tol, 0});
        m.push_back({sim::method::rkf78, tol, 0});
        m.push_back({sim::method::bulirsch_stoer, tol, 0});
    }
    for (double spp : {100.0, 1000.0}) {
        m.push_back({sim::method::rk4, 0, spp});
        m.push_back({sim::method::symplectic, 0, spp});
    }
    return m;
}

struct bench_args {
    int repeat = 5;
    std::size_t samples = 1000;
};

void run_bench(const bench_args& a) {
    fmt::print("kyvadlo bench sim: {} samples per trajectory, median of {} runs, error estimate off\n",
               a.samples, a.repeat);
    fmt::print("error: largest |angle - reference| over the samples, rad; reference: the closed form "
               "where one exists, else rkf78 in long double at 1e-17\n\n");
    fmt::print("| case | method | tol / steps per T | max error [rad] | estimate [rad] | time [ms] | rhs evals |\n");
    fmt::print("|---|---|---|---|---|---|---|\n");
    for (const auto& c : cases()) {
        const double t_end = c.periods * c.m.time_scale();
        const auto times = sim::sample_times(t_end, a.samples);
        std::vector<sim::state4> ref;
        if (c.m.has_closed_form()) {
            sim::integrate_options o;
            o.how = sim::method::exact;
            ref = sim::simulate(c.m, c.s, times, o).x;
        } else {
            ref = sim::integrate_reference(c.m, {c.s.phi0, c.s.dphi0, c.s.gamma0, c.s.dgamma0}, times);
        }
        for (const auto& bm : methods()) {
            if (bm.how == sim::method::exact && !c.m.has_closed_form()) continue;
            if (bm.how == sim::method::symplectic && (c.m.is_double() || c.m.c > 0)) continue;
            sim::integrate_options o;
            o.how = bm.how;
            if (bm.tol > 0) o.tol = bm.tol;
            if (bm.steps_per_period > 0) o.step = c.m.time_scale() / bm.steps_per_period;
            o.estimate_error = false;
            std::vector<double> ms;
            sim::trajectory tr;
            for (int r = 0; r < a.repeat; ++r) {
                const auto t0 = std::chrono::steady_clock::now();
                tr = sim::simulate(c.m, c.s, times, o);
                ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            }
            std::sort(ms.begin(), ms.end());
            double err = 0;
            for (std::size_t i = 0; i < times.size(); ++i) {
                err = std::fmax(err, std::fabs(tr.x[i][0] - ref[i][0]));
                if (c.m.is_double()) err = std::fmax(err, std::fabs(tr.x[i][2] - ref[i][2]));
            }
            o.estimate_error = true;
            const double est = sim::simulate(c.m, c.s, times, o).error_estimate;
            const std::string param = bm.tol > 0 ? fmt::format("{:g}", bm.tol)
                                      : bm.steps_per_period > 0 ? fmt::format("{:g}/T", bm.steps_per_period)
                                                                : std::string("-");
            fmt::print("| {} | {} | {} | {:.2e} | {:.2e} | {:.3f} | {} |\n", c.name,
                       sim::to_string(bm.how), param, err, est, ms[ms.size() / 2], tr.rhs_evals);
        }
    }
}

}  // namespace

void add_bench_command(CLI::App& app) {
    auto* bench = app.add_subcommand("bench", "Benchmarks (speed against error); not tests");
    bench->require_subcommand(1);
    auto a = std::make_shared<bench_args>();
    auto* sim_cmd = bench->add_subcommand(
        "sim", "Every model and method: largest error against the exact or reference solution, "
               "and the time per trajectory (Markdown table)");
    sim_cmd->add_option("--repeat", a->repeat, "Timed runs per entry (the median is shown)")
        ->check(CLI::Range(1, 1000))
        ->capture_default_str();
    sim_cmd->add_option("--samples", a->samples, "Samples per trajectory")
        ->check(CLI::Range(2, 10'000'000))
        ->capture_default_str();
    sim_cmd->callback([a] { run_bench(*a); });
}

}  // namespace kyvadlo::cli
