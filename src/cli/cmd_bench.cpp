// kyvadlo bench sim: for each model and method, the largest error against the exact solution
// (or the long-double reference) and the time per trajectory. A benchmark, not a test.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/scene_options.hpp"
#include "cli/render_args.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "scene/animate.hpp"
#include "scene/scene.hpp"
#include "sim/simulate.hpp"
#include "video/encoder.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <sys/resource.h>
#include <unistd.h>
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
        m.push_back({sim::method::dop853, tol, 0});
        m.push_back({sim::method::rosenbrock4, tol, 0});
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
            if (bm.how == sim::method::rosenbrock4 && c.m.is_double()) continue;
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

struct video_bench_args {
    std::vector<std::string> scenes = {"scenes/teaching/01-large-amplitude.toml", "scenes/teaching/06-phase-flow.toml"};
    int width = 1920, height = 1080, fps = 60;
    double seconds = 3;
    int repeat = 3;
    std::vector<std::string> sets;  // --set KEY=VALUE
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The process's CPU time so far (all threads, user and system), seconds.
double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    auto s = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    return s(u.ru_utime) + s(u.ru_stime);
}

// One scene: the pipeline (final and draft) and the encoder-only ceiling, each `repeat` times in
// turn (the machine drifts; interleaving keeps the ratio honest), medians printed.
void video_bench_scene(const std::string& file, const video_bench_args& a, const std::filesystem::path& dir) {
    scene::parse_options po = scene_options("cs", "");
    const scene::scene as_written = scene::parse_scene_file(file, po);
    po.sets = a.sets;
    scene::scene sc = scene::parse_scene_file(file, po);
    if (!sc.animation) throw usage_error(fmt::format("{}: not an animation (no [video] table)", file));
    // The measured size, rate and length are the bench's own options: a --set of them would be
    // accepted and then replaced.
    const auto& w = as_written.video;
    if (sc.video.width != w.width || sc.video.height != w.height || sc.video.fps_num != w.fps_num || sc.video.fps_den != w.fps_den ||
        sc.video.frames != w.frames)
        throw usage_error(fmt::format("{}: --set changes video.size, video.fps or video.duration, which bench video takes from --width, "
                                      "--height, --fps and --seconds: give those instead", file));
    sc.video.width = a.width;
    sc.video.height = a.height;
    sc.width_pt = a.width;
    sc.height_pt = a.height;
    sc.video.fps_num = a.fps;
    sc.video.fps_den = 1;
    sc.video.frames = std::llround(a.seconds * a.fps);
    // The ceiling's frames: the same frames, already drawn and converted.
    auto frames = scene::render_frames(sc, sc.video.frames);
    video::encoder_options eo;
    eo.width = a.width;
    eo.height = a.height;
    eo.fps_num = a.fps;
    eo.crf = sc.video.crf;
    eo.preset = sc.video.preset;
    std::vector<double> final_fps, draft_fps, ceiling_fps, ratios, sim_ms, final_cpu, ceiling_cpu;
    int workers = 0;
    auto pipeline = [&](bool draft) {
        scene::animate_request req;
        req.out_dir = dir.string();
        req.quality = draft ? "draft" : "";
        const double cpu0 = cpu_seconds();
        const auto rep = scene::render_animation(sc, req);
        (draft ? draft_fps : final_fps).push_back(double(rep.frames) / rep.seconds);
        if (!draft) {
            final_cpu.push_back(1e3 * (cpu_seconds() - cpu0) / double(rep.frames));
            sim_ms.push_back(1e3 * rep.sim_seconds);
            workers = std::max(workers, rep.workers);
        }
    };
    for (int r = 0; r < a.repeat; ++r) {
        // The final pipeline and the ceiling back to back, so that each ratio compares runs
        // made within seconds of each other (the machine's speed drifts over minutes).
        pipeline(false);
        const auto t0 = std::chrono::steady_clock::now();
        const double cpu0 = cpu_seconds();
        {
            video::encoder enc((dir / "ceiling.mp4").string(), eo);
            for (auto& f : frames) enc.write(f);
            enc.finish();
        }
        ceiling_cpu.push_back(1e3 * (cpu_seconds() - cpu0) / double(frames.size()));
        ceiling_fps.push_back(double(frames.size()) / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        ratios.push_back(final_fps.back() / ceiling_fps.back());
        pipeline(true);
    }
    std::vector<double> sorted = ratios;
    std::sort(sorted.begin(), sorted.end());
    fmt::print("| {} | {:.1f} | {:.1f} | {:.1f} | {:.2f} ({:.2f}-{:.2f}) | {:.2f} / {:.2f} | {} | {:.0f} |\n", sc.name, median(final_fps),
               median(draft_fps), median(ceiling_fps), median(ratios), sorted.front(), sorted.back(), median(final_cpu),
               median(ceiling_cpu), workers, median(sim_ms));
}

void run_video_bench(const video_bench_args& a) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / fmt::format("kyvadlo-bench-{}", ::getpid());
    create_output_folder(dir.string());
    fmt::print("kyvadlo bench video: {}x{}, {} fps, {} s ({} frames) a run, median of {}; this machine: {} cores\n\n", a.width, a.height,
               a.fps, a.seconds, std::llround(a.seconds * a.fps), a.repeat, std::thread::hardware_concurrency());
    fmt::print("| scene | pipeline, final (frames/s) | pipeline, draft: CRF 28, ultrafast | libx264 alone on the same frames "
               "(the ceiling) | final / ceiling: median of the back-to-back pairs (range) | CPU time a frame, final / ceiling (ms, all "
               "threads) | drawing threads | trajectories (ms) |\n"
               "|---|---|---|---|---|---|---|---|\n");
    try {
        for (const auto& file : a.scenes) video_bench_scene(file, a, dir);
    } catch (...) {
        fs::remove_all(dir);
        throw;
    }
    fs::remove_all(dir);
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

    auto v = std::make_shared<video_bench_args>();
    auto* video_cmd = bench->add_subcommand("video", "Frames per second of an animation against the encoder-only ceiling (Markdown table)");
    video_cmd->add_option("--scene", v->scenes, "Animation scenes")->capture_default_str();
    video_cmd->add_option("--repeat", v->repeat, "Runs of each measurement (the median is shown)")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    // The bounds of a scene's [video] size.
    const auto even = CLI::Validator(
        [](std::string& t) {
            long long n = 1;
            const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
            return ec != std::errc{} || end != t.data() + t.size() || n % 2 ? std::string("an even number of pixels") : std::string();
        },
        "EVEN");
    video_cmd->add_option("--width", v->width, "Frame width, px (even)")->check(CLI::Range(16, 7680) & even)->capture_default_str();
    video_cmd->add_option("--height", v->height, "Frame height, px (even)")->check(CLI::Range(16, 4320) & even)->capture_default_str();
    video_cmd->add_option("--fps", v->fps, "Frames per second")->check(CLI::Range(1, 240))->capture_default_str();
    video_cmd->add_option("--seconds", v->seconds, "Length rendered")->check(in_range(0.1, 600))->capture_default_str();
    add_set_option(*video_cmd, v->sets);
    video_cmd->callback([v] { run_video_bench(*v); });
    add_accuracy_bench(*bench);
    add_hard_cases_bench(*bench);
}

}  // namespace kyvadlo::cli
