// kyvadlo simulate: a trajectory of any model at N equally spaced times, as CSV or JSON.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/json_writer.hpp"
#include "core/error.hpp"
#include "core/npy.hpp"
#include "sim/simulate.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <iterator>
#include <thread>
#include <string_view>
#include <memory>
#include <vector>

#include <fmt/compile.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::cli {

namespace {

struct simulate_args {
    model_options model;
    std::string t_end, method = "auto", tol = "1e-10", step = "0", out, columns;
    long long samples = 0;
    long long max_steps = 100'000'000;
    bool no_error_estimate = false;
    int threads = 0;  // 0: one per core
};

// The columns a run can write, in their default order; gamma and dgamma only for the double model.
// The driven model's energy is not conserved: beside it, the work the drive has done and the
// energy the damping has taken since t = 0 (per m l^2, kept in the state's last two components),
// so energy - energy(0) = drive_work - damping_loss checks the integration.
constexpr std::array<std::string_view, 9> all_columns{"t",      "phi",    "dphi", "gamma", "dgamma", "energy", "energy-above-minimum",
                                                      "drive_work", "damping_loss"};
constexpr std::string_view default_columns = "t,phi,dphi,energy", default_double_columns = "t,phi,dphi,gamma,dgamma,energy",
                           default_driven_columns = "t,phi,dphi,energy,drive_work,damping_loss";

// Indices into all_columns of `list` (comma-separated names; "" the model's default).
std::vector<std::size_t> parse_columns(const std::string& list, const sim::model& m) {
    const bool two = m.is_double(), driven = m.is_driven();
    const std::string_view l =
        list.empty() ? (two ? default_double_columns : driven ? default_driven_columns : default_columns) : std::string_view(list);
    std::vector<std::size_t> out;
    for (std::size_t a = 0; a <= l.size();) {
        const std::size_t b = std::min(l.find(',', a), l.size());
        const std::string_view name = l.substr(a, b - a);
        const auto it = std::find(all_columns.begin(), all_columns.end(), name);
        const bool of_double = name == "gamma" || name == "dgamma", of_driven = name == "drive_work" || name == "damping_loss";
        if (it == all_columns.end() || (!two && of_double) || (!driven && of_driven))
            throw value_error("--columns", fmt::format("'{}'", list),
                              two      ? "comma-separated names of t, phi, dphi, gamma, dgamma, energy, energy-above-minimum"
                              : driven ? "comma-separated names of t, phi, dphi, energy, energy-above-minimum, drive_work, damping_loss"
                                       : "comma-separated names of t, phi, dphi, energy, energy-above-minimum (gamma and dgamma: the "
                                         "double model; drive_work and damping_loss: the driven one)");
        if (std::find(out.begin(), out.end(), std::size_t(it - all_columns.begin())) != out.end())
            throw value_error("--columns", fmt::format("'{}'", list), fmt::format("each column once ('{}' twice)", name));
        out.push_back(std::size_t(it - all_columns.begin()));
        a = b + 1;
    }
    return out;
}

// Column `c` (an index into all_columns) of sample i.
double column_value(const sim::trajectory& tr, std::size_t i, std::size_t c) {
    if (c == 0) return tr.t[i];
    if (c <= 4) return tr.x[i][c - 1];
    if (c == 5) return sim::energy(tr.m, tr.x[i]);
    if (c == 6) return sim::energy_above_minimum(tr.m, tr.x[i]);
    return tr.x[i][c - 5];  // drive_work, damping_loss: the driven model's x[2], x[3]
}

std::vector<std::string_view> names_of(const std::vector<std::size_t>& cols) {
    std::vector<std::string_view> names;
    for (std::size_t c : cols) names.push_back(all_columns[c]);
    return names;
}


// Rows are formatted with compiled format strings (parsed once, at compile time). The longest
// shortest-round-trip double ("-2.2250738585072014e-308") and its separator, or a column's name
// and its comma: a buffer of that many a value holds any output, so the numbers are written
// straight into it through a plain pointer (a back_inserter checks the room at every write).
constexpr std::size_t max_number_chars = 25;

std::string to_csv(const sim::trajectory& tr, const std::vector<std::size_t>& cols) {
    std::string s((tr.t.size() + 1) * cols.size() * max_number_chars, '\0');
    char* out = fmt::format_to(s.data(), "{}\n", fmt::join(names_of(cols), ","));
    for (std::size_t i = 0; i < tr.t.size(); ++i)
        for (std::size_t k = 0; k < cols.size(); ++k) {
            out = fmt::format_to(out, FMT_COMPILE("{}"), column_value(tr, i, cols[k]));
            *out++ = k + 1 < cols.size() ? ',' : '\n';
        }
    s.resize(std::size_t(out - s.data()));
    return s;
}

// The CSV's columns as a NumPy structured array (numpy.load(FILE)["phi"]).
std::string to_npy(const sim::trajectory& tr, const std::vector<std::size_t>& cols) {
    std::vector<double> v;
    v.reserve(tr.t.size() * cols.size());
    for (std::size_t i = 0; i < tr.t.size(); ++i)
        for (std::size_t c : cols) v.push_back(column_value(tr, i, c));
    return encode_npy(names_of(cols), v);
}

std::string to_json(const sim::trajectory& tr, const std::vector<std::size_t>& cols, double seconds) {
    const bool two = tr.m.is_double();
    json_writer j;
    j.reserve((tr.t.size() + 1) * (cols.size() * max_number_chars + 4) + 1024);
    j.begin_object().field("model", sim::to_string(tr.m.kind));
    j.key("parameters").begin_object();
    if (two)
        j.field("m1", tr.m.m1).field("m2", tr.m.m2).field("l1", tr.m.l1).field("l2", tr.m.l2);
    else
        j.field("l", tr.m.l).field("c", tr.m.c);
    if (tr.m.is_driven())
        j.field("drive", tr.m.drive).field("omega_drive", tr.m.omega_drive).field("drive_phase", tr.m.drive_phase);
    j.field("g", tr.m.g).end_object();
    j.field("method", sim::to_string(tr.used));
    if (tr.tol > 0) j.field("tol", tr.tol);
    if (tr.step > 0) j.field("step", tr.step);
    j.field("error_estimate", tr.error_estimate).field("error_basis", tr.error_basis);
    // The part of the estimate that the inputs' last bits may move: the computation's own is
    // the rest.
    if (tr.error_basis.find("inputs") != std::string::npos)
        j.field("error_of_computation", tr.computation_error).field("error_from_inputs", tr.input_error);
    // One estimate per column of the samples: the angles' error says nothing of the rates'.
    if (tr.error_basis != "not estimated") {
        j.key("error_estimates").begin_object().field("phi", tr.component_error[0]).field("dphi", tr.component_error[1]);
        if (two) j.field("gamma", tr.component_error[2]).field("dgamma", tr.component_error[3]);
        j.field("energy", tr.energy_error);
        if (tr.m.is_driven()) j.field("drive_work", tr.component_error[2]).field("damping_loss", tr.component_error[3]);
        j.end_object();
    }
    j.field("rhs_evaluations", tr.rhs_evals).field("steps", tr.steps).field("seconds", seconds);
    j.key("columns").begin_array();
    for (const auto c : names_of(cols)) j.value(c);
    j.end_array().key("samples").begin_array();
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
        j.begin_array();
        for (std::size_t c : cols) j.value(column_value(tr, i, c));
        j.end_array();
    }
    j.end_array().end_object();
    return j.str() + "\n";
}

void run_simulate(const simulate_args& a) {
    const sim::model m = to_model(a.model);
    const sim::initial_state s = to_state(a.model);
    const std::vector<std::size_t> cols = parse_columns(a.columns, m);
    const double t_end = parse_option("--t-end", a.t_end, quantity::time);
    if (!(t_end > 0.0))
        throw value_error("--t-end", a.t_end, "a duration > 0 s");
    if (a.samples < 2 || a.samples > 100'000'000)
        throw value_error("--samples", fmt::format("{}", a.samples), "an integer from 2 to 100000000");
    const auto how = sim::parse_method(a.method);
    if (!how) throw value_error("--method", fmt::format("'{}'", a.method), sim::method_names());
    sim::integrate_options opt;
    opt.how = *how;
    opt.tol = parse_option("--tol", a.tol, quantity::plain);
    opt.step = parse_option("--step", a.step, quantity::time);
    if (a.max_steps < 1) throw value_error("--max-steps", fmt::format("{}", a.max_steps), "an integer >= 1");
    opt.max_steps = std::size_t(a.max_steps);
    opt.estimate_error = !a.no_error_estimate;
    opt.threads = a.threads > 0 ? a.threads : int(std::max(1u, std::thread::hardware_concurrency()));

    const auto times = sim::sample_times(t_end, std::size_t(a.samples));
    const auto t0 = std::chrono::steady_clock::now();
    const sim::trajectory tr = sim::simulate(m, s, times, opt);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (a.out.ends_with(".json")) emit(a.out, to_json(tr, cols, seconds));
    else if (a.out.ends_with(".npy")) emit(a.out, to_npy(tr, cols));
    else emit(a.out, to_csv(tr, cols));
}

}  // namespace

void add_simulate_command(CLI::App& app) {
    auto a = std::make_shared<simulate_args>();
    auto* sub = app.add_subcommand(
        "simulate", "Trajectory at N equally spaced times over [0, T] (both ends), as CSV "
                    "(t,phi,dphi,energy; double: t,phi,dphi,gamma,dgamma,energy; driven: t,phi,dphi,energy,drive_work,damping_loss, "
                    "where energy - energy(0) = drive_work - damping_loss), JSON (-o "
                    "FILE.json, with the method and the error estimate) or NumPy (-o FILE.npy: a structured "
                    "array with the CSV's columns as float64). Output is SI.");
    add_model_options(*sub, a->model, true);
    add_drive_options(*sub, a->model);
    sub->add_option("--t-end", a->t_end, "End time T, s")->required();
    sub->add_option("--samples", a->samples, "Number of samples N >= 2, both ends included")->required();
    sub->add_option("--method", a->method,
                    "auto | exact | dopri5 | dop853 | rosenbrock4 | rkf78 | bulirsch-stoer | symplectic | rk4; auto: the "
                    "closed form where one exists, else dop853 (double pendulum); for the damped pendulum "
                    "rosenbrock4 (c >= 10 w max(1, (1e-8/tol)^(1/4))), dop853 (c < 10 w, tol <= 1e-9) or dopri5; "
                    "for the driven one dop853 (tol <= 1e-9) or dopri5 (it takes neither exact, rosenbrock4 nor symplectic)")
        ->capture_default_str();
    sub->add_option("--tol", a->tol, "Local error tolerance per step of the adaptive methods, absolute (rad, rad/s); the resulting global error is estimated and reported in JSON")
        ->capture_default_str();
    sub->add_option("--step", a->step, "Fixed step of rk4 and symplectic, s; 0: (T0/2pi) tol^(1/4)")
        ->capture_default_str();
    sub->add_option("--max-steps", a->max_steps, "Refuse integrations needing more steps")
        ->capture_default_str();
    sub->add_flag("--no-error-estimate", a->no_error_estimate,
                  "Skip the companion run that estimates the global error (about half the time)");
    sub->add_option("--threads", a->threads, "Threads (default: one per core): with two, the error estimate's companion run goes beside the main one; the output is the same for any count")
        ->check(CLI::Range(1, 256));
    sub->add_option("--columns", a->columns,
                    "Comma-separated columns to write, in this order, of t, phi, dphi, gamma, dgamma (double model), energy and "
                    "energy-above-minimum (the energy less its value at rest at the bottom, >= 0: for a log axis); default "
                    "t,phi,dphi,energy (double: t,phi,dphi,gamma,dgamma,energy)");
    sub->add_option("-o,--output", a->out, "Output file (.json for JSON, .npy for NumPy, else CSV); standard output (CSV) if absent");
    sub->callback([a] { run_simulate(*a); });
}

}  // namespace kyvadlo::cli
