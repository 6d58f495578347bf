// kyvadlo bench accuracy: the work-precision report (CSV, Markdown, and the diagram as a scene
// rendered like any other) and the table of the period approximations; scipy's points join
// from a peer CSV.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/scene_options.hpp"
#include "scene/work_precision_scene.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "scene/animate.hpp"
#include "scene/build_figure.hpp"
#include "scene/panels/panel_unit.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene.hpp"
#include "sim/exact_simple.hpp"
#include "sim/sim_log.hpp"
#include "sim/integrate.hpp"
#include "sim/period.hpp"
#include "sim/work_precision.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <sstream>
#include <thread>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

namespace fs = std::filesystem;

struct accuracy_args {
    std::string out = "output/accuracy";
    std::size_t samples = 1000;
    int repeat = 5;
    double long_periods = 1e5;
    std::vector<std::string> peers;  // CSV files of other tools' points
    std::string export_dir;          // where to write each case and its reference, for peers
    std::string style = "thesis";    // the diagram's style: a name or a .toml file
};

// A case and its reference as JSON, for a peer script to integrate and measure alike.
void export_case(const sim::accuracy_case& c, std::size_t samples, const fs::path& dir, int index) {
    const auto times = sim::sample_times(c.t_end, samples);
    const auto ref = sim::reference_for(c, times);
    std::string j = fmt::format("{{\n\"name\": \"{}\",\n\"kind\": \"{}\",\n\"w2\": {:.17g}, \"c\": {:.17g}, \"g\": {:.17g}, "
                                "\"m1\": {:.17g}, \"m2\": {:.17g}, \"l1\": {:.17g}, \"l2\": {:.17g},\n\"x0\": [{:.17g}, {:.17g}, {:.17g}, {:.17g}],\n"
                                "\"energy\": {},\n\"reference\": \"{}\",\n\"times\": [",
                                c.name, sim::to_string(c.m.kind), c.m.g / c.m.l, c.m.c, c.m.g, c.m.m1, c.m.m2, c.m.l1, c.m.l2, c.s.phi0,
                                c.s.dphi0, c.s.gamma0, c.s.dgamma0, c.energy ? "true" : "false", ref.basis);
    for (std::size_t i = 0; i < times.size(); ++i) j += fmt::format("{}{:.17g}", i ? ", " : "", times[i]);
    j += "],\n\"ref\": [";
    for (std::size_t i = 0; i < times.size(); ++i) j += fmt::format("{}[{:.17g}, {:.17g}, {:.17g}, {:.17g}]", i ? ", " : "", ref.x[i][0], ref.x[i][1], ref.x[i][2], ref.x[i][3]);
    j += "]\n}\n";
    write_file_atomic((dir / fmt::format("case-{:02d}.json", index)).string(), j);
}

// One point of the report, kyvadlo's or a peer's.
struct row {
    std::string tool, case_name, method, param;
    double error = 0, ms = 0;
    std::size_t rhs = 0;
};

std::string param_of(const sim::accuracy_point& p) {
    if (p.tol > 0) return fmt::format("tol {:g}", p.tol);
    if (p.steps_per_period > 0) return fmt::format("{:g}/T", p.steps_per_period);
    return p.how == sim::method::automatic ? "default" : "-";
}

std::vector<row> read_peer(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw usage_error(fmt::format("--peer '{}': cannot read it", path));
    std::vector<row> rows;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        if (++n == 1 || line.empty()) continue;  // header
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) f.push_back(cell);
        if (f.size() < 7) throw usage_error(fmt::format("{}:{}: expected tool,case,method,param,error,ms,rhs_evals", path, n));
        try {
            rows.push_back({f[0], f[1], f[2], f[3], std::stod(f[4]), std::stod(f[5]), std::size_t(std::stoull(f[6]))});
        } catch (const std::exception&) {
            throw usage_error(fmt::format("{}:{}: a number was expected in error, ms, rhs_evals", path, n));
        }
    }
    return rows;
}

// The fastest point of `tool` on a case with error at most `level`.
const row* best(const std::vector<row>& rows, const std::string& tool, const std::string& c, double level) {
    const row* b = nullptr;
    for (const auto& r : rows)
        if (r.tool == tool && r.case_name == c && r.method != "auto" && r.error <= level && (!b || r.ms < b->ms)) b = &r;
    return b;
}

std::string period_table() {
    std::string md = "| approximation | 0-30° | 0-60° | 0-90° | 0-120° | 0-150° | 0-179° | ns / evaluation |\n|---|---|---|---|---|---|---|---|\n";
    const double deg = std::numbers::pi / 180;
    for (const auto& ap : sim::period_approximations()) {
        md += fmt::format("| {} ({}) |", ap.label, ap.name);
        for (double top : {30.0, 60.0, 90.0, 120.0, 150.0, 179.0}) {
            double worst = 0;
            for (int i = 1; i <= 2000; ++i) {
                const double a = top * deg * i / 2000;
                worst = std::max(worst, std::fabs(ap.ratio(a) / sim::period_ratio_exact(a) - 1));
            }
            md += fmt::format(" {:.1e} |", worst);
        }
        volatile double sink = 0;
        const int n = 200000;
        const auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < n; ++i) sink = sink + ap.ratio(0.1 + 2.9 * i / n);
        md += fmt::format(" {:.0f} |\n", std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / n);
    }
    return md;
}

// The closed form's equally spaced samples (1000 over 10 periods, as in the cases above) made
// both ways: through the nome series (its harmonics) and by the Jacobi functions' addition
// theorems; the time of a sample, the sampler's making included (median of 21 runs), and how far
// apart the two ways are.
std::string closed_form_table() {
    std::string md = "| start | harmonics | nome series [ns a sample] | addition theorems [ns a sample] | largest difference [rad] |\n|---|---|---|---|---|\n";
    const double deg = std::numbers::pi / 180;
    sim::model m;
    m.kind = sim::model_kind::simple;
    const auto times = sim::sample_times(10 * m.time_scale(), 1000);
    const long double h = static_cast<long double>(times[1]) - times[0];
    struct start {
        std::string name;
        double phi0, v0;
    };
    for (const start& st : {start{"10 deg", 10 * deg, 0}, start{"90 deg", 90 * deg, 0}, start{"170 deg", 170 * deg, 0},
                            start{"175 deg", 175 * deg, 0}, start{"179.99 deg", 179.99 * deg, 0},
                            start{"rotating, v0 = 2.5 w", 0, 2.5 * m.omega()}}) {
        const sim::simple_exact ex(m.g / m.l, st.phi0, st.v0);
        // The two ways alternate, run by run: a machine's speed can drift from minute to minute.
        std::vector<sim::state2> x[2] = {std::vector<sim::state2>(times.size()), std::vector<sim::state2>(times.size())};
        std::vector<double> runs[2];
        std::size_t harmonics = 0;
        for (int r = 0; r < 21; ++r)
            for (int way = 0; way < 2; ++way) {
                const auto t0 = std::chrono::steady_clock::now();
                sim::simple_exact_samples samples(ex, h, 0.0, way == 0 ? sim::simple_exact_samples::series_harmonics : 0);
                samples.fill(std::span<const double>(times), std::span<sim::state2>(x[way]));
                runs[way].push_back(std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / double(times.size()));
                if (way == 0) harmonics = samples.harmonics();
            }
        double ns[2];
        for (int way = 0; way < 2; ++way) {
            std::sort(runs[way].begin(), runs[way].end());
            ns[way] = runs[way][runs[way].size() / 2];
        }
        double apart = 0;
        for (std::size_t i = 0; i < times.size(); ++i) apart = std::max(apart, std::fabs(x[0][i][0] - x[1][i][0]));
        md += fmt::format("| {} | {} | {} | {:.0f} | {:.1e} |\n", st.name, harmonics == 0 ? std::string("- (too many)") : std::to_string(harmonics),
                          harmonics == 0 ? std::string("-") : fmt::format("{:.0f}", ns[0]), ns[1], apart);
    }
    return md;
}

// The diagram: its scene and data written beside the report, then rendered as `kyvadlo
// render` renders it (the same parse and drawing), so that it can be restyled and rendered again.
void draw_diagram(const std::vector<sim::accuracy_case>& cases, const std::vector<row>& rows, const std::string& style,
                  const render::style& st, const fs::path& out) {
    std::vector<scene::wp_case> panels;
    for (const auto& c : cases) panels.push_back({c.name, c.energy ? "relative energy error" : "largest angle error", c.energy ? "" : "rad"});
    std::vector<scene::wp_point> points;
    for (const auto& r : rows) points.push_back({r.tool, r.case_name, r.method, r.error, r.ms});
    const fs::path file = scene::write_work_precision_scene(panels, points, style, st, out);
    const scene::parse_options po = scene_options("cs", "");
    const scene::scene sc = scene::parse_scene_file(file.string(), po);
    scene::render_request req;
    req.out_dir = out.string();
    (void)scene::render_scene(sc, req);
}

void run_accuracy(const accuracy_args& a) {
    const fs::path out(a.out);
    // The style is checked before the minutes of measuring; the scene names it, as a path
    // from anywhere when it is a file.
    const std::string style = a.style.ends_with(".toml") ? fs::absolute(a.style).string() : a.style;
    const render::style st = scene::load_style(style, {(data_dir() / "styles").string()});
    create_output_folder(out.string());
    const auto cases = sim::accuracy_cases(a.long_periods);
    if (!a.export_dir.empty()) {
        create_output_folder(a.export_dir);
        for (std::size_t i = 0; i < cases.size(); ++i) export_case(cases[i], a.samples, a.export_dir, int(i));
        fmt::print("Written: {} cases and their references into {}\n", cases.size(), terminal_safe(a.export_dir));
        return;
    }
    std::vector<row> rows;
    std::map<std::string, std::string> basis;
    for (const auto& c : cases) {
        const int repeat = c.energy ? 1 : a.repeat;
        const auto res = sim::work_precision(c, a.samples, repeat);
        for (const auto& p : res.points)
            rows.push_back({"kyvadlo", p.case_name, p.how == sim::method::automatic ? std::string("auto") : std::string(sim::to_string(p.how)),
                            p.how == sim::method::automatic ? fmt::format("default: {}", sim::to_string(p.used)) : param_of(p), p.error,
                            p.ms, p.rhs_evals});
        basis[c.name] = res.reference_error > 0 ? fmt::format("{} (own error <= {:.1e} rad)", res.reference_basis, res.reference_error)
                                                : res.reference_basis;
    }
    for (const auto& p : a.peers)
        for (auto& r : read_peer(p)) rows.push_back(std::move(r));

    std::string csv = "tool,case,method,param,error,ms,rhs_evals\n";
    std::string full = "| tool | case | method | parameter | error | time [ms] | rhs evals |\n|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
        csv += fmt::format("{},{},{},{},{:.3e},{:.5g},{}\n", r.tool, r.case_name, r.method, r.param, r.error, r.ms, r.rhs);
        full += fmt::format("| {} | {} | {} | {} | {:.2e} | {:.4g} | {} |\n", r.tool, r.case_name, r.method, r.param, r.error, r.ms, r.rhs);
    }
    const bool peer = !a.peers.empty();
    std::string summary = fmt::format(
        "kyvadlo bench accuracy: {} samples a trajectory, median of {} runs (1 for the long run); this machine: {} cores\n\n"
        "| case | reference | auto: method, error, ms | fastest at error <= 1e-6 | fastest at error <= 1e-10 |{}\n|---|---|---|---|---|{}\n",
        a.samples, a.repeat, std::thread::hardware_concurrency(), peer ? " scipy's fastest at <= 1e-6 | kyvadlo faster by |" : "",
        peer ? "---|---|" : "");
    for (const auto& c : cases) {
        const row* au = nullptr;
        for (const auto& r : rows)
            if (r.tool == "kyvadlo" && r.case_name == c.name && r.method == "auto") au = &r;
        auto cell = [](const row* r) { return r ? fmt::format("{} {}: {:.1e}, {:.3g} ms", r->method, r->param, r->error, r->ms) : std::string("none"); };
        const row* b6 = best(rows, "kyvadlo", c.name, 1e-6);
        summary += fmt::format("| {} | {} | {} | {} | {} |", c.name, basis[c.name], au ? fmt::format("{}, {:.1e}, {:.3g}", au->param.substr(9), au->error, au->ms) : "-",
                               cell(b6), cell(best(rows, "kyvadlo", c.name, 1e-10)));
        if (peer) {
            const row* s6 = best(rows, "scipy", c.name, 1e-6);
            summary += fmt::format(" {} | {} |", cell(s6), s6 && b6 ? fmt::format("{:.0f}x", s6->ms / b6->ms) : "-");
        }
        summary += "\n";
    }
    const std::string periods = period_table();
    const std::string closed = closed_form_table();
    write_file_atomic((out / "accuracy.csv").string(), csv);
    write_file_atomic((out / "accuracy.md").string(), summary + "\n" + full + "\n### Period approximations: largest relative error of T over the amplitude range\n\n" + periods +
                                                          "\n### The closed form's samples, two ways\n\n" + closed);
    draw_diagram(cases, rows, style, st, out);
    fmt::print("{}\nPeriod approximations: largest |T_approx / T - 1| over each amplitude range, and the cost of one evaluation\n\n{}\n", summary, periods);
    fmt::print("The closed form's samples (1000 over 10 periods), through the nome series and by the addition theorems\n\n{}\n", closed);
    fmt::print("Written: {0}/accuracy.csv, {0}/accuracy.md, {0}/work-precision.csv, {0}/work-precision.toml, {0}/work-precision.svg, "
               "{0}/work-precision.png\n",
               terminal_safe(out.string()));
}

// What each scene computes: the methods and tolerances its trajectories used, their largest
// estimated error in radians and in pixels at the scene's output size, and the time.
struct scenes_args {
    std::vector<std::string> paths;  // scene files or folders; empty: every ready gallery
};

void run_scenes_report(const scenes_args& a) {
    std::vector<std::string> files;
    std::vector<std::string> roots = a.paths;
    if (roots.empty())
        for (const char* g : {"thesis", "examples", "chaos", "teaching"}) roots.push_back((data_dir() / "scenes" / g).string());
    for (const auto& r : roots) {
        if (fs::is_directory(r)) {
            std::vector<std::string> in;
            for (const auto& e : fs::directory_iterator(r))
                if (e.path().extension() == ".toml") in.push_back(e.path().string());
            std::sort(in.begin(), in.end());
            files.insert(files.end(), in.begin(), in.end());
        } else {
            files.push_back(r);
        }
    }
    const scene::parse_options po = scene_options("cs", "");
    fmt::print("kyvadlo bench scenes: what each scene computes (every trajectory with its error estimate on); this machine: {} cores\n\n",
               std::thread::hardware_concurrency());
    fmt::print("| scene | output | methods (tolerance or step) | trajectories, samples | largest estimated error [rad] | [px] | computing [ms] |\n");
    fmt::print("|---|---|---|---|---|---|---|\n");
    for (const auto& f : files) {
        const scene::scene sc = scene::parse_scene_file(f, po);
        std::vector<sim::sim_record> recs;
        const auto t0 = std::chrono::steady_clock::now();
        {
            sim::sim_log log;
            if (sc.animation) scene::compute_animation_states(sc);
            else (void)scene::build_figure(sc);
            recs = log.records();
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        std::map<std::string, std::size_t> methods;
        double err = 0;
        bool estimated = false;
        std::size_t samples = 0;
        for (const auto& r : recs) {
            const std::string key = r.used == sim::method::exact ? std::string("exact")
                                    : r.chaotic                 ? fmt::format("{} {:g} (chaotic: no error estimate)", sim::to_string(r.used), r.tol)
                                    : r.tol > 0                 ? fmt::format("{} {:g}", sim::to_string(r.used), r.tol)
                                                                : fmt::format("{} h = {:.3g} s", sim::to_string(r.used), r.step);
            ++methods[key];
            if (!r.chaotic) err = std::max(err, r.error_estimate), estimated = true;
            samples += r.samples;
        }
        std::string how;
        for (const auto& [k, n] : methods) how += fmt::format("{}{} ({})", how.empty() ? "" : ", ", k, n);
        if (how.empty()) how = "closed forms only (periods, modes, level curves)";
        const std::string out = sc.animation ? fmt::format("{}x{} px, {} frames", sc.video.width, sc.video.height, sc.video.frames)
                                             : fmt::format("{:.0f}x{:.0f} px", sc.width_pt * sc.dpi / 72, sc.height_pt * sc.dpi / 72);
        const double ppr = scene::pixels_per_radian(sc);
        fmt::print("| {} | {} | {} | {}, {} | {} | {} | {:.1f} |\n", sc.name, out, how, recs.size(), samples,
                   !estimated ? "-" : fmt::format("{:.1e}", err), !estimated || ppr == 0 ? "-" : fmt::format("{:.1e}", err * ppr), ms);
        // A time series draws more than angles (rates, the energy, its relative error): each
        // curve's own row gives the estimated error of what it draws, in the quantity's units.
        for (std::size_t i = 0; i < sc.panels.size(); ++i) {
            const auto& unit = *sc.panels[i].unit;
            if (!unit.curve_reports) continue;
            const auto curves = unit.curve_reports(sc, sc.panels[i]);
            for (std::size_t k = 0; k < curves.size(); ++k) {
                const auto& c = curves[k];
                const std::string m = c.used == sim::method::exact ? std::string("exact")
                                      : c.tol > 0                 ? fmt::format("{} {:g}", sim::to_string(c.used), c.tol)
                                                                  : fmt::format("{} h = {:.3g} s", sim::to_string(c.used), c.step);
                fmt::print("| {} panel {} curve {}: {} | | {} | 1, {} | {:.1e} ({}) | | |\n", sc.name, i + 1, k + 1, c.quantity, m, c.samples,
                           c.error, c.unit);
            }
        }
    }
}

}  // namespace

void add_accuracy_bench(CLI::App& bench) {
    auto sa = std::make_shared<scenes_args>();
    auto* sc = bench.add_subcommand("scenes", "What each scene computes: methods, tolerances, the largest estimated error in radians "
                                              "and in pixels at its output size, and the time (Markdown table)");
    sc->add_option("paths", sa->paths, "Scene files or folders (default: every ready gallery)");
    sc->callback([sa] { run_scenes_report(*sa); });

    auto a = std::make_shared<accuracy_args>();
    auto* sub = bench.add_subcommand("accuracy", "Work-precision report: every method over a ladder of tolerances on the hard cases "
                                                 "(CSV, Markdown, and the work-precision diagram as a scene: its data, work-precision.toml, SVG and PNG), "
                                                 "and the period approximations' errors");
    sub->add_option("-o,--output", a->out, "Output folder")->capture_default_str();
    sub->add_option("--samples", a->samples, "Samples per trajectory")->check(CLI::Range(3, 1'000'000))->capture_default_str();
    sub->add_option("--repeat", a->repeat, "Timed runs per point (the median is kept)")->check(CLI::Range(1, 100))->capture_default_str();
    sub->add_option("--long-periods", a->long_periods, "Periods of the long energy run")->check(in_range(10, 1e7))->capture_default_str();
    sub->add_option("--peer", a->peers, "CSV of another tool's points (tool,case,method,param,error,ms,rhs_evals), e.g. from bench/scipy_accuracy.py");
    sub->add_option("--style", a->style, "The diagram's style: a name from the styles folder or a .toml file (written into work-precision.toml)")
        ->capture_default_str();
    sub->add_option("--export", a->export_dir, "Only write each case and its reference (JSON) into this folder, for bench/scipy_accuracy.py");
    sub->callback([a] { run_accuracy(*a); });
}

}  // namespace kyvadlo::cli
