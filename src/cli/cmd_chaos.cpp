// kyvadlo lyapunov | flipmap: the double pendulum's chaos.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/json_writer.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "cli/scene_options.hpp"
#include "scene/limits.hpp"
#include "scene/panels/panel_unit.hpp"
#include "scene/render_batch.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"
#include "sim/flip_map.hpp"
#include "sim/driven.hpp"
#include "sim/lyapunov.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

struct lyapunov_args {
    model_options model;
    std::string t_end = "100", tol = "1e-10", renorm = "0.5", method = "variational", limit = "0.01";
    double max_steps = scene::limits{}.max_steps;
    bool json = false;
    int transient = -1;  // drive periods; -1: not given (300 for the driven model)
};

// The driven pendulum's exponent: renormalised once a drive period (sim/driven.hpp), over the
// drive periods that --t-end spans after --transient of them.
void run_driven_lyapunov(const lyapunov_args& a, const sim::model& m, const sim::initial_state& s) {
    const lyapunov_args defaults;
    if (a.renorm != defaults.renorm)
        throw value_error("--renormalise", a.renorm, "the default: the driven model is renormalised once a drive period");
    if (a.method != "variational") throw value_error("--method", fmt::format("'{}'", a.method), "variational (the driven model's one method)");
    const double t_end = parse_option("--t-end", a.t_end, quantity::time), tol = parse_option("--tol", a.tol, quantity::plain);
    const double period = 2.0 * std::numbers::pi / m.omega_drive;
    if (!(t_end >= 2.0 * period && t_end / period <= 1e6))
        throw value_error("--t-end", a.t_end, fmt::format("a duration of 2 to 1e6 drive periods ({:.6g} s each)", period));
    if (!(tol >= 1e-15 && tol <= 1e-3)) throw value_error("--tol", a.tol, "a tolerance in [1e-15, 1e-3]");
    const int transient = a.transient < 0 ? 300 : a.transient;
    const int periods = int(std::lround(t_end / period));
    const auto r = sim::driven_lyapunov(m, s, transient, periods, tol);
    // The two halves' difference says how far the average has settled.
    const double spread = std::fabs(r.first_half - r.second_half);
    if (a.json) {
        json_writer j;
        j.begin_object().field("lambda_max", r.lambda).field("first_half", r.first_half).field("second_half", r.second_half);
        j.field("transient_periods", double(transient)).field("periods", double(periods)).field("drive_period", period).field("tol", tol);
        j.end_object();
        fmt::print("{}\n", j.str());
        return;
    }
    fmt::print("largest Lyapunov exponent: {:.6g} 1/s (variational, {} drive periods of {:.6g} s after {}, tolerance {:g})\n",
               r.lambda, periods, period, transient, tol);
    fmt::print("convergence: {:.6g} 1/s over the first half, {:.6g} 1/s over the second\n", r.first_half, r.second_half);
    fmt::print("{}\n", r.lambda > 2.0 * spread ? "chaotic: the exponent is positive, clear of its halves' spread"
                        : r.lambda < -2.0 * spread ? "regular: the orbit is attracted to a periodic one"
                                                   : "undecided: the exponent is not clear of zero by twice its halves' spread");
}

void run_lyapunov(const lyapunov_args& a) {
    sim::model m = to_model(a.model);
    if (m.is_driven()) return run_driven_lyapunov(a, m, to_state(a.model));
    if (a.transient >= 0) throw value_error("--transient", fmt::format("{}", a.transient), "only with --model driven");
    if (!m.is_double()) throw value_error("--model", fmt::format("'{}'", a.model.model), "double or driven (the exponent is for the double and the driven pendulum)");
    const sim::initial_state s = to_state(a.model);
    sim::validate(m, s);  // the ranges simulate's inputs have: no speed, mass or length overflows the energy
    sim::lyapunov_options o;
    o.t_end = parse_option("--t-end", a.t_end, quantity::time);
    o.tol = parse_option("--tol", a.tol, quantity::plain);
    o.renormalise = parse_option("--renormalise", a.renorm, quantity::time);
    if (!(o.tol >= 1e-15 && o.tol <= 1e-3)) throw value_error("--tol", a.tol, "a tolerance in [1e-15, 1e-3]");
    if (a.method == "variational") o.how = sim::lyapunov_method::variational;
    else if (a.method == "two-trajectories") o.how = sim::lyapunov_method::two_trajectories;
    else throw value_error("--method", fmt::format("'{}'", a.method), "variational, two-trajectories");
    const double limit = parse_option("--display-limit", a.limit, quantity::angle);
    if (!(o.t_end > 0 && o.t_end <= 1e7)) throw value_error("--t-end", a.t_end, "a duration from 0 to 1e7 s");
    if (!(o.renormalise > 0 && o.renormalise <= o.t_end && o.t_end / o.renormalise <= sim::max_renormalisations))
        throw value_error("--renormalise", a.renorm, fmt::format("an interval in (0, t-end] s, at most {:g} of them in t-end", sim::max_renormalisations));
    if (!(limit > 0 && limit <= 10)) throw value_error("--display-limit", a.limit, "an angle from 0 to 10 rad");
    // The variational method integrates 20 equations, the two trajectories 8, instead of 4.
    // The main run, and three companions at a second tolerance for the uncertainty.
    const double speed = std::max(std::fabs(s.dphi0), std::fabs(s.dgamma0));
    const auto steps = [&](double tol) {
        return (o.how == sim::lyapunov_method::variational ? 5 : 2) * scene::trajectory_steps(std::sqrt(m.g / m.l1), speed, 1, o.t_end, tol);
    };
    scene::check_steps(steps(o.tol) + 3 * steps(sim::lyapunov_companion_tol(o.tol)), a.max_steps, "lyapunov", "--max-steps");
    const auto est = sim::largest_lyapunov_with_uncertainty(m, s, o);
    const auto& r = est.main;
    // Only an exponent clear of zero by twice its uncertainty makes a horizon; one consistent
    // with zero is regular motion as far as this run can tell.
    const bool positive = r.lambda_max > 2.0 * est.uncertainty;
    const double horizon = positive ? sim::predictability_horizon(r.lambda_max, o.tol, limit)
                                    : std::numeric_limits<double>::infinity();
    if (a.json) {
        json_writer j;
        j.begin_object().field("lambda_max", r.lambda_max).field("uncertainty", est.uncertainty).field("uncertainty_basis", est.basis);
        j.key("companions").begin_array();
        for (double c : est.companions) j.value(c);
        j.end_array().field("companion_spread", est.companion_spread).field("batch_standard_error", est.batch_error);
        j.field("method", a.method).field("t_end", o.t_end);
        j.field("tol", o.tol).field("display_limit", limit).field("predictability_horizon", horizon);
        j.key("convergence").begin_array();
        for (std::size_t i = 0; i < r.t.size(); ++i) j.begin_array().value(r.t[i]).value(r.running[i]).end_array();
        j.end_array().end_object();
        fmt::print("{}\n", j.str());
        return;
    }
    fmt::print("largest Lyapunov exponent: {:.6g} +- {:.2g} 1/s ({}, {} s, tolerance {:g})\n", r.lambda_max, est.uncertainty, a.method,
               o.t_end, o.tol);
    fmt::print("uncertainty: {} (the companions' exponents {:.6g}, {:.6g}, {:.6g})\n", est.basis, est.companions[0], est.companions[1],
               est.companions[2]);
    const std::size_t n = r.running.size();
    fmt::print("convergence: at t = {:g} s: {:.6g}, {:g} s: {:.6g}, {:g} s: {:.6g}\n", r.t[n / 4], r.running[n / 4],
               r.t[n / 2], r.running[n / 2], r.t[n - 1], r.running[n - 1]);
    if (std::isfinite(horizon))
        fmt::print("predictability horizon: {:.3g} s (an error of {:g} grows to {:g} rad)\n", horizon, o.tol, limit);
    else
        fmt::print("predictability horizon: none found (the exponent is not clear of zero by twice its uncertainty: "
                   "regular motion as far as this run tells)\n");
}

struct flipmap_args {
    model_options model;
    int size = 200, threads = 0;
    double max_steps = scene::limits{}.max_steps;
    std::string t_max = "", tol = "1e-8", out, lang = "cs", style;
};

// A number of the command line within the flip-map kind's declared range for `key`.
double declared_option(const std::string& option, const std::string& text, std::string_view key) {
    const scene::key_decl& k = scene::declared_panel_key("flip-map", key);
    const double v = parse_option(option, text, k.value->q);
    if (!(v >= k.value->lo && v <= k.value->hi)) throw value_error(option, text, k.allowed);
    return v;
}

// The picture is a one-panel scene of the flip-map kind, rendered as `kyvadlo render` renders
// (styles, languages, notes), into the file -o names; made before the map is computed, so that
// a bad style fails at once.
scene::scene flipmap_scene(const flipmap_args& a, const sim::model& m, double t_max, double tol) {
    namespace fs = std::filesystem;
    const std::string t = fmt::format("{:.3g}", t_max);
    std::string t_cs = t;  // the Czech title's decimal comma
    std::replace(t_cs.begin(), t_cs.end(), '.', ',');
    const std::string text = fmt::format(
        "[scene]\nname = {}\nsize = [\"15cm\", \"12cm\"]\ndpi = 200\n\n[model]\nkind = \"double\"\nl1 = {}\nl2 = {}\nm1 = {}\nm2 = {}\ng = {}\n\n"
        "[[panel]]\nkind = \"flip-map\"\nsize = {}\nt_max = {}\ntol = {}\n"
        "title = {{ cs = \"čas do převrácení, {}×{}, <i>t</i> ≤ {} s\", en = \"flip time, {}×{}, <i>t</i> ≤ {} s\" }}\n",
        scene::toml_quote(fs::path(a.out).stem().string()), m.l1, m.l2, m.m1, m.m2, m.g, a.size, t_max, tol, a.size, a.size,
        t_cs, a.size, a.size, t);
    scene::parse_options po = scene_options(a.lang, a.style);
    po.limits.max_steps = a.max_steps;
    return scene::parse_scene_text(text, "kyvadlo flipmap", po);
}

void run_flipmap(const flipmap_args& a) {
    sim::model m = to_model(a.model);
    m.kind = sim::model_kind::double_pendulum;
    sim::validate(m);
    const double t_max = a.t_max.empty() ? sim::default_flip_t_max(m) : declared_option("--t-max", a.t_max, "t_max");
    if (!(t_max > 0)) throw value_error("--t-max", a.t_max, "a duration from 0 to 1e6 s (0 excluded: leave --t-max out for the default)");
    const double tol = declared_option("--tol", a.tol, "tol");
    const double cells = double(a.size) * a.size;
    if (cells > scene::max_grid_cells)
        throw value_error("--size", fmt::format("{}", a.size), fmt::format("at most {:g} starts in all ({} per side)", scene::max_grid_cells,
                                                                           int(std::sqrt(scene::max_grid_cells))));
    scene::check_steps(scene::trajectory_steps(std::sqrt(m.g / m.l1), 0, cells, t_max, tol), a.max_steps, "flipmap", "--max-steps");
    if (a.out.empty()) throw value_error("-o", "''", "a file name ending in .csv, .png, .svg or .pdf");
    const std::string ext = std::filesystem::path(a.out).extension().string();
    const bool csv = ext == ".csv";
    std::optional<scene::scene> picture;
    if (!csv) {
        if (ext.empty() || !scene::is_figure_format(ext.substr(1))) throw value_error("-o", a.out, "a file name ending in .csv, .png, .svg, .pdf, .ps or .eps");
        const scene::key_decl& size = scene::declared_panel_key("flip-map", "size");
        if (a.size > size.value->hi)
            throw value_error("--size", fmt::format("{}", a.size), fmt::format("at most {:g} for a picture (CSV output takes up to 20000)", size.value->hi));
        picture = flipmap_scene(a, m, t_max, tol);
    }
    const auto fm = sim::compute_flip_map(m, a.size, t_max, tol, a.threads);
    fmt::print("flip map {}x{}: {} of {} starts integrated, {} more taken from (-phi0, -gamma0) by the symmetry, the rest "
               "cannot flip by energy; {:.2f} s on {} thread(s)\n",
               a.size, a.size, fm.integrated, std::size_t(a.size) * a.size, fm.mirrored, fm.seconds, fm.threads);
    if (csv) {
        std::string text = "phi0,gamma0,t_flip\n";
        for (int j = 0; j < a.size; ++j)
            for (int i = 0; i < a.size; ++i) {
                const double t = fm.t_flip[std::size_t(j) * a.size + i];
                text += t >= 0 ? fmt::format("{},{},{}\n", sim::flip_map_angle(a.size, i), sim::flip_map_angle(a.size, j), t)
                               : fmt::format("{},{},\n", sim::flip_map_angle(a.size, i), sim::flip_map_angle(a.size, j));
            }
        write_file_atomic(a.out, text);
        fmt::print("{}\n", terminal_safe(a.out));
        return;
    }
    scene::scene& sc = *picture;
    sc.panels.front().joined_rows = std::make_shared<const std::vector<double>>(fm.t_flip);  // computed above, drawn as it is
    const std::string dir = std::filesystem::path(a.out).parent_path().string();
    scene::render_request req;
    req.out_dir = dir.empty() ? "." : dir;
    req.formats = scene::parse_format_list(ext.substr(1));
    const auto rep = scene::render_scene(sc, req);
    for (const auto& note : rep.notes) fmt::print("note: {}\n", terminal_safe(note));
    fmt::print("{}\n", terminal_safe(rep.files.front().path));
}

}  // namespace

void add_chaos_commands(CLI::App& app) {
    auto l = std::make_shared<lyapunov_args>();
    l->model.model = "double";
    auto* ly = app.add_subcommand("lyapunov", "The double or driven pendulum's largest Lyapunov exponent (1/s), its convergence, and (double) the predictability horizon");
    add_model_options(*ly, l->model, true);
    add_drive_options(*ly, l->model);
    ly->add_option("--transient", l->transient, "Driven model: drive periods left out before the average (default 300)")->check(CLI::Range(0, 1000000));
    ly->add_option("--t-end", l->t_end, "Duration, s")->capture_default_str();
    ly->add_option("--tol", l->tol, "Local error tolerance per step of dop853, absolute (rad, rad/s)")->capture_default_str();
    ly->add_option("--renormalise", l->renorm, "Interval between renormalisations, s")->capture_default_str();
    ly->add_option("--method", l->method, "variational | two-trajectories")->capture_default_str();
    ly->add_option("--display-limit", l->limit, "The angle error a picture can show, for the predictability horizon (rad or deg)")->capture_default_str();
    ly->add_option("--max-steps", l->max_steps, "Refuse a run estimated to need more integration steps")
        ->check(in_range(1, scene::max_steps_ceiling))
        ->capture_default_str();
    ly->add_flag("--json", l->json, "JSON output: lambda_max and its uncertainty in 1/s, uncertainty_basis, companions (their exponents), companion_spread, batch_standard_error, predictability_horizon in s, convergence [[t, lambda]]");
    ly->callback([l] { run_lyapunov(*l); });

    auto f = std::make_shared<flipmap_args>();
    f->model.model = "double";
    auto* fl = app.add_subcommand("flipmap", "Flip-time map of the double pendulum from rest over (phi0, gamma0) in [-pi, pi]^2, as a figure or CSV");
    add_model_options(*fl, f->model, false);
    fl->add_option("--size", f->size, "Starts per side (N x N)")->check(CLI::Range(2, 20000))->capture_default_str();
    fl->add_option("--t-max", f->t_max, "Longest time integrated, s (default 100 sqrt(l1/g))");
    fl->add_option("--tol", f->tol, "Local error tolerance per step of dop853, absolute (rad, rad/s)")->capture_default_str();
    fl->add_option("--threads", f->threads, "Worker threads (default: one per core)")->check(CLI::Range(1, 256));
    fl->add_option("--max-steps", f->max_steps, "Refuse a map estimated to need more integration steps")
        ->check(in_range(1, scene::max_steps_ceiling))
        ->capture_default_str();
    fl->add_option("--lang", f->lang, "Label language of the figure: cs or en")->capture_default_str();
    fl->add_option("--style", f->style, "The figure's style: a name from the styles folder or a .toml file (default: thesis)");
    fl->add_option("-o,--output", f->out, "FILE.csv (phi0,gamma0,t_flip; empty t_flip: no flip) or FILE.png/.svg/.pdf")->required();
    fl->callback([f] { run_flipmap(*f); });
}

}  // namespace kyvadlo::cli
