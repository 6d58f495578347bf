// kyvadlo bifurcation: the driven pendulum's stroboscopic points against one parameter, as CSV.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "sim/driven.hpp"

#include <algorithm>
#include <iterator>
#include <memory>
#include <thread>
#include <tuple>
#include <vector>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

struct bifurcation_args {
    model_options model;
    std::string param = "drive", from, to, tol = "1e-10", method = "dop853";
    long long steps = 0;
    int transient = 300, points = 64, threads = 0;
    std::string out;
};

void run_bifurcation(const bifurcation_args& a) {
    const sim::model m = to_model(a.model);
    if (!m.is_driven()) throw value_error("--model", fmt::format("'{}'", a.model.model), "driven (a bifurcation diagram of the drive)");
    const sim::initial_state s = to_state(a.model);
    const auto p = sim::parse_drive_parameter(a.param);
    if (!p) throw value_error("--param", fmt::format("'{}'", a.param), "drive, omega-drive, c");
    const quantity q = *p == sim::drive_parameter::drive ? quantity::plain
                       : *p == sim::drive_parameter::c  ? quantity::rate
                                                         : quantity::angular_velocity;
    const double from = parse_option("--from", a.from, q), to = parse_option("--to", a.to, q);
    if (!(to > from)) throw value_error("--to", a.to, fmt::format("a value above --from ({})", a.from));
    // Each end must itself be a valid model: said at the option, with the model's range.
    for (const auto& [name, text, v] : {std::tuple{"--from", a.from, from}, std::tuple{"--to", a.to, to}}) {
        try {
            (void)sim::with_parameter(m, *p, v);
        } catch (const value_error& e) {
            throw value_error(name, text, e.allowed());
        }
    }
    if (a.steps < 2 || a.steps > 1'000'000) throw value_error("--steps", fmt::format("{}", a.steps), "an integer from 2 to 1000000");
    sim::stroboscope_options o;
    o.transient = a.transient;
    o.points = a.points;
    o.tol = parse_option("--tol", a.tol, quantity::plain);
    if (!(o.tol >= 1e-15 && o.tol <= 1e-1)) throw value_error("--tol", a.tol, "a tolerance in [1e-15, 0.1]");
    const auto how = sim::parse_method(a.method);
    if (!how) throw value_error("--method", fmt::format("'{}'", a.method), sim::method_names());
    o.how = *how == sim::method::automatic ? sim::method::dop853 : *how;
    const double work = double(a.steps) * double(a.transient + a.points);
    if (work > 1e9)
        throw value_error("--steps", fmt::format("{}", a.steps),
                          fmt::format("steps x (transient + points) up to 1e9 drive periods (here {:.3g})", work));
    const int threads = a.threads > 0 ? a.threads : int(std::max(1u, std::thread::hardware_concurrency()));
    const auto v = sim::parameter_values(from, to, std::size_t(a.steps));
    const auto cols = sim::bifurcation_columns(m, *p, v, s, o, threads);
    std::string text = fmt::format("{},phi,dphi\n", sim::to_string(*p));
    auto it = std::back_inserter(text);
    for (std::size_t i = 0; i < v.size(); ++i)
        for (const auto& x : cols[i]) fmt::format_to(it, FMT_COMPILE("{},{},{}\n"), v[i], x[0], x[1]);
    emit(a.out, text);
}

}  // namespace

void add_bifurcation_command(CLI::App& app) {
    auto a = std::make_shared<bifurcation_args>();
    a->model.model = "driven";
    auto* sub = app.add_subcommand(
        "bifurcation", "The driven pendulum's stroboscopic points (at t = 2 pi n / W, after a transient) against one "
                       "parameter, as CSV: the parameter's value, phi wrapped to [-pi, pi), dphi; a row a point");
    add_model_options(*sub, a->model, true);
    add_drive_options(*sub, a->model);
    sub->add_option("--param", a->param, "The parameter swept: drive (A, 1/s^2), omega-drive (W, rad/s) or c (1/s)")->capture_default_str();
    sub->add_option("--from", a->from, "The parameter's first value")->required();
    sub->add_option("--to", a->to, "The parameter's last value (> --from)")->required();
    sub->add_option("--steps", a->steps, "Values from --from to --to, both included (>= 2)")->required();
    sub->add_option("--transient", a->transient, "Drive periods left out before the points")->check(CLI::Range(0, 1000000))->capture_default_str();
    sub->add_option("--points", a->points, "Stroboscopic points kept per value, one a drive period")->check(CLI::Range(1, 1000000))->capture_default_str();
    sub->add_option("--method", a->method, "dopri5 | dop853 | rkf78 | bulirsch-stoer | rk4 (the methods that take a time-dependent equation; auto: dop853)")
        ->capture_default_str();
    sub->add_option("--tol", a->tol, "Local error tolerance per step, absolute (rad, rad/s)")->capture_default_str();
    sub->add_option("--threads", a->threads, "Worker threads, a value each (default: one per core); the output is the same for any count")
        ->check(CLI::Range(1, 256));
    sub->add_option("-o,--output", a->out, "Output CSV file; standard output if absent");
    sub->callback([a] { run_bifurcation(*a); });
}

}  // namespace kyvadlo::cli
