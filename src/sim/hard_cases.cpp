#include "sim/hard_cases.hpp"

#include "sim/simulate.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace {

constexpr double deg = std::numbers::pi / 180.0;

model single(model_kind kind, double c = 0.0, double l = 1.0) {
    model m;
    m.kind = kind;
    m.c = c;
    m.l = l;
    return m;
}

// The row of a result against reference states at the same times.
hard_case_row compare(std::string name, const trajectory& tr, const std::vector<state4>& ref, std::span<const std::size_t> at = {}) {
    hard_case_row r;
    r.name = std::move(name);
    r.estimate = tr.error_estimate;
    r.computation = tr.computation_error;
    const std::size_t n = at.empty() ? ref.size() : at.size();
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t i = at.empty() ? j : at[j];
        const double e = std::fabs(tr.x[i][0] - ref[j][0]);
        if (e >= r.error) {
            r.error = e;
            r.value = tr.x[i][0];
            r.reference = ref[j][0];
        }
    }
    return r;
}

trajectory run(const model& m, const initial_state& s, std::span<const double> times, method how, double tol = 1e-10, double step = 0.0) {
    integrate_options o;
    o.how = how;
    o.tol = tol;
    o.step = step;
    return simulate(m, s, times, o);
}

// The closed form against the stored mpmath references, each case at each sample count.
void closed_form_cases(const std::filesystem::path& data, std::vector<hard_case_row>& out) {
    const auto file = data / "closed_form_hard.csv";
    std::ifstream in(file);
    if (!in) throw std::runtime_error(fmt::format("{}: cannot be read (the closed form's references)", file.string()));
    struct stored {
        double phi0 = 0, v0 = 0, w2 = 0, t_end = 0;
        std::size_t n = 0;
        std::vector<std::size_t> at;
        std::vector<state4> ref;
    };
    std::map<std::string, stored> cases;
    std::vector<std::string> order;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::vector<std::string> f;
        for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
        if (f.size() != 10) throw std::runtime_error(fmt::format("{}: a row without 10 fields", file.string()));
        const std::string key = f[0] + ", " + f[5] + " samples";
        if (!cases.count(key)) order.push_back(key);
        stored& c = cases[key];
        c.phi0 = std::stod(f[1]);
        c.v0 = std::stod(f[2]);
        c.w2 = std::stod(f[3]);
        c.t_end = std::stod(f[4]);
        c.n = std::stoul(f[5]);
        c.at.push_back(std::stoul(f[6]));
        c.ref.push_back({std::stod(f[8]), std::stod(f[9]), 0.0, 0.0});
    }
    for (const auto& key : order) {
        const stored& c = cases.at(key);
        model m = single(model_kind::simple);
        m.g = c.w2;
        const auto times = sample_times(c.t_end, c.n);
        out.push_back(compare("exact, " + key, run(m, {c.phi0, c.v0}, times, method::exact), c.ref, c.at));
    }
}

}  // namespace

std::vector<hard_case_row> run_hard_cases(const std::filesystem::path& data) {
    std::vector<hard_case_row> out;
    closed_form_cases(data, out);

    // Stiff damping, c = 1e4 against w^2 = 980, every adaptive method at three tolerances.
    {
        const model m = single(model_kind::damped, 1e4, 0.01);
        const initial_state s{170 * deg, 0};
        const auto times = sample_times(10.0, 11);
        const auto ref = integrate_reference(m, {s.phi0, s.dphi0, 0, 0}, times);
        for (const method how : {method::dopri5, method::dop853, method::rosenbrock4, method::rkf78, method::bulirsch_stoer})
            for (const double tol : {3e-11, 1e-9, 1e-8})
                out.push_back(compare(fmt::format("stiff damping c = 1e4, {} tol {:g}", to_string(how), tol), run(m, s, times, how, tol), ref));
    }
    // 1e5 periods of a 90 deg swing by the symplectic method, against the closed form.
    {
        const model m = single(model_kind::simple);
        const initial_state s{90 * deg, 0};
        const double period = simple_exact(m.g / m.l, s.phi0, 0).period();
        const auto times = sample_times(1e5 * period, 1001);
        const auto ref = run(m, s, times, method::exact).x;
        out.push_back(compare("1e5 periods at 90 deg, symplectic step 0.02 s", run(m, s, times, method::symplectic, 1e-10, 0.02), ref));
    }
    // Extreme lengths (w^2 from 9.8e-6 to 9.8e6), integrated, against the closed form.
    for (const double l : {1e-6, 1e6}) {
        const model m = single(model_kind::simple, 0.0, l);
        const initial_state s{120 * deg, 0};
        const auto times = sample_times(20.0 * m.time_scale(), 401);
        const auto ref = run(m, s, times, method::exact).x;
        for (const method how : {method::dop853, method::dopri5})
            out.push_back(compare(fmt::format("l = {:g} m at 120 deg, {}", l, to_string(how)), run(m, s, times, how, 1e-10), ref));
    }
    // The inverted start, damped, and the chaotic double pendulum, against long-double runs.
    {
        const model m = single(model_kind::damped, 0.1);
        const initial_state s{std::numbers::pi - 1e-3, 0};
        const auto times = sample_times(20.0, 201);
        const auto ref = integrate_reference(m, {s.phi0, 0, 0, 0}, times);
        for (const method how : {method::dop853, method::dopri5, method::rosenbrock4})
            out.push_back(compare(fmt::format("damped c = 0.1 from pi - 1e-3, {}", to_string(how)), run(m, s, times, how, 1e-10), ref));
    }
    {
        model m;
        m.kind = model_kind::double_pendulum;
        const initial_state s{120 * deg, 0, -30 * deg, 0};
        const auto times = sample_times(10.0, 201);
        const auto ref = integrate_reference(m, {s.phi0, 0, s.gamma0, 0}, times);
        for (const double tol : {1e-8, 1e-10, 1e-12})
            out.push_back(compare(fmt::format("double pendulum 120/-30 deg over 10 s, dop853 tol {:g}", tol), run(m, s, times, method::dop853, tol), ref));
    }
    return out;
}

}  // namespace kyvadlo::sim
