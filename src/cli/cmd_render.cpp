// kyvadlo render | gallery | list: scenes to figures.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/quote.hpp"
#include "scene/animate.hpp"
#include "scene/shards.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>

#include <unistd.h>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::cli {

namespace {

namespace fs = std::filesystem;

std::vector<render::format> parse_formats(const std::string& list) {
    std::vector<render::format> out;
    if (list.empty()) return out;
    std::size_t start = 0;
    while (start <= list.size()) {
        const auto comma = list.find(',', start);
        const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const auto f = render::parse_format(item);
        if (!f) throw value_error("--format", fmt::format("'{}'", item), std::string(render::format_names) + " (comma-separated)");
        out.push_back(*f);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

struct render_args {
    std::vector<std::string> scenes;
    std::string out = "output", formats, style, lang = "cs", gallery, quality;
    bool quiet = false;
    int threads = 0;  // 0: one per core
    double dpi = 0;   // 0: the scene's
    scene::limits limits;
    std::string shard;  // I/N: animations by frames, galleries by scenes
    std::string data_root;  // data panels' files may lie below this folder
};

void render_all(const std::vector<std::string>& files, const render_args& a, const std::string& out_dir) {
    scene::parse_options po;
    po.lang = a.lang;
    po.style_override = a.style;
    po.style_dirs = {(data_dir() / "styles").string()};
    po.dpi = a.dpi;
    po.limits = a.limits;
    po.data_root = a.data_root;
    scene::render_request req;
    req.out_dir = out_dir;
    if (!a.quality.empty() && a.quality != "draft" && a.quality != "final")
        throw value_error("--quality", fmt::format("'{}'", a.quality), "draft, final");
    // Parse every scene first: a bad file stops the run before anything is written.
    std::vector<scene::scene> scenes, animations;
    for (const auto& f : files) {
        auto sc = scene::parse_scene_file(f, po);
        for (const auto& p : sc.panels)
            for (const auto& w : p.warnings) fmt::print(stderr, "kyvadlo: warning: {}\n", terminal_safe(w));
        (sc.animation ? animations : scenes).push_back(std::move(sc));
    }
    // Outputs are named by the scene's name: two scenes of one name would write the same files,
    // one of them lost, which one depending on timing.
    std::map<std::string, std::string> owner;
    for (const auto* list : {&scenes, &animations})
        for (const auto& sc : *list)
            if (const auto [it, fresh] = owner.emplace(sc.name, sc.file); !fresh)
                throw usage_error(fmt::format("{} and {} both name their output '{}' in {}: allowed: one scene of a name in one render "
                                              "(rename one with [scene] name, or render them into different folders)",
                                              it->second, sc.file, sc.name, out_dir));
    // png is both: a figure's PNG and an animation's numbered frames (a gallery may hold both).
    const bool png = a.formats == "png";
    const bool video_format = a.formats == "mp4" || a.formats == "webm" || png;
    if (!animations.empty() && !a.formats.empty() && !video_format)
        throw value_error("--format", fmt::format("'{}'", a.formats), "mp4, webm or png for an animation");
    if (!scenes.empty() && video_format && !png)
        throw value_error("--format", fmt::format("'{}'", a.formats), std::string(render::format_names) + " for a figure");
    if (!video_format || png) req.formats = parse_formats(a.formats);
    const auto shard = a.shard.empty() ? std::optional<scene::shard_id>{} : scene::parse_shard(a.shard);
    if (shard) {
        // Figures with flip maps: bands of rows (render_figure_shard refuses any other figure).
        for (const auto& sc : scenes) {
            const auto path = scene::render_figure_shard(sc, out_dir, *shard, {a.quality, a.formats, a.style, a.lang});
            if (!a.quiet) fmt::print("{}  (shard {} of {}; join with: kyvadlo merge {} -o {})\n", terminal_safe(path), shard->index, shard->count,
                                  terminal_safe(sc.file), terminal_safe(out_dir));
        }
        scenes.clear();
    }
    for (const auto& sc : animations) {
        scene::animate_request ar;
        ar.out_dir = out_dir;
        ar.workers = a.threads;
        ar.format = video_format ? a.formats : "";
        ar.quality = a.quality;
        ar.progress = !a.quiet && ::isatty(2);
        if (shard) {
            const auto path = scene::render_animation_shard(sc, ar, *shard, {a.quality, ar.format, a.style, a.lang});
            if (!a.quiet) fmt::print("{}  (shard {} of {}; join with: kyvadlo merge {} -o {})\n", terminal_safe(path), shard->index, shard->count,
                                  terminal_safe(sc.file), terminal_safe(out_dir));
            continue;
        }
        const auto rep = scene::render_animation(sc, ar);
        for (const auto& w : rep.warnings) fmt::print(stderr, "kyvadlo: warning: {}\n", terminal_safe(w));
        if (!a.quiet)
            fmt::print("{}  ({} frames, {} bytes; trajectories in {:.1f} ms; {:.2f} s, {:.0f} frames/s, {} drawing thread{})\n", terminal_safe(rep.path),
                       rep.frames, rep.bytes, 1e3 * rep.sim_seconds, rep.seconds, double(rep.frames) / rep.seconds, rep.workers,
                       rep.workers == 1 ? "" : "s");
    }
    if (scenes.empty()) return;
    // Scenes run on the worker threads, and each scene's formats on the threads left; the
    // bytes do not depend on the order or the thread anything runs in.
    struct job {
        scene::render_report report;
        std::exception_ptr failure;
    };
    std::vector<job> jobs(scenes.size());
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t n_threads = a.threads > 0 ? std::size_t(a.threads) : hw;
    const std::size_t scene_threads = std::min(n_threads, scenes.size());
    req.threads = int(std::max<std::size_t>(1, n_threads / scene_threads));
    const auto t0 = std::chrono::steady_clock::now();
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t k = next++; k < scenes.size(); k = next++) {
            if (interrupt_requested()) break;  // the scenes not started yet are not started
            try {
                jobs[k].report = scene::render_scene(scenes[k], req);
            } catch (...) {
                jobs[k].failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < scene_threads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    for (const auto& j : jobs)
        if (j.failure) std::rethrow_exception(j.failure);
    throw_if_interrupted();
    for (const auto& j : jobs) {
        for (const auto& w : j.report.warnings) fmt::print(stderr, "kyvadlo: warning: {}\n", terminal_safe(w));
        for (const auto& n : j.report.notes) fmt::print(stderr, "note: {}\n", terminal_safe(n));
    }
    if (a.quiet) return;
    std::size_t n_files = 0;
    for (const auto& j : jobs)
        for (const auto& f : j.report.files) {
            ++n_files;
            fmt::print("{}  ({} bytes; computed in {:.1f} ms, drawn and encoded in {:.1f} ms for all formats)\n", terminal_safe(f.path), f.bytes,
                       1e3 * j.report.build_seconds, 1e3 * j.report.draw_seconds);
        }
    fmt::print("{} scene(s), {} file(s) in {:.2f} s on {} thread(s)\n", scenes.size(), n_files,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), n_threads);
}

std::vector<std::string> scenes_of(const fs::path& dir) {
    std::vector<std::string> files;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".toml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::string> gallery_names() {
    std::vector<std::string> names;
    const fs::path dir = data_dir() / "scenes";
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_directory()) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

void add_render_options(CLI::App& sub, render_args& a) {
    sub.add_option("-o,--output", a.out, "Output folder (created if missing)")->capture_default_str();
    sub.add_option("--format", a.formats, "Figures: svg,pdf,png,ps,eps (comma-separated); animations: mp4, webm or png (frames). Default: the scene's");
    sub.add_option("--style", a.style, "Style name (styles/NAME.toml) or the path of any .toml file, instead of the scene's");
    sub.add_option("--lang", a.lang, "Language of the labels: cs or en")->capture_default_str();
    sub.add_flag("--quiet", a.quiet, "Print nothing but errors");
    sub.add_option("--quality", a.quality, "Animations: draft (fast, crf 28, ultrafast) or final (the scene's crf and preset)");
    sub.add_option("--dpi", a.dpi, "PNG resolution instead of the scene's")->check(in_range(10, 2400));
    sub.add_option("--max-pixels", a.limits.max_pixels, "Refuse figures whose PNG would have more pixels")
        ->check(in_range(1, scene::max_pixels_ceiling))
        ->capture_default_str();
    sub.add_option("--max-frames", a.limits.max_frames, "Refuse animations with more frames")
        ->transform(whole_in_range(1, scene::max_frames_ceiling))
        ->capture_default_str();
    sub.add_option("--max-steps", a.limits.max_steps, "Refuse scenes estimated to need more integration steps (all panels together)")
        ->check(in_range(1, scene::max_steps_ceiling))
        ->capture_default_str();
    sub.add_option("--shard", a.shard, "I/N: render only the I-th of N parts (an animation's frames, a flip map's rows, a gallery's scenes); "
                                       "kyvadlo merge joins an animation's or a flip map's parts")
        // Empty would read as "not given" and render everything.
        ->check(CLI::Validator([](std::string& t) { return t.empty() ? std::string("an empty shard: give I/N, e.g. 1/4") : std::string(); },
                               "I/N"));
    sub.add_option("--data-root", a.data_root, "Data panels' CSV files and the scene's style file may lie anywhere below this "
                                               "folder (default: only in the scene file's folder or below)");
    sub.add_option("--threads", a.threads, "Worker threads (default: one per core); the output is the same for any count")
        ->check(CLI::Range(1, 256));
}

}  // namespace

void add_render_commands(CLI::App& app) {
    auto a = std::make_shared<render_args>();
    auto* render = app.add_subcommand("render", "Render scene files (TOML) to SVG, PDF, PNG, PS or EPS");
    render->add_option("scenes", a->scenes, "Scene files")->required();
    add_render_options(*render, *a);
    render->callback([a] { render_all(a->scenes, *a, a->out); });

    auto g = std::make_shared<render_args>();
    auto* gallery = app.add_subcommand("gallery", "Render a ready set of scenes (scenes/NAME/) into output/NAME/");
    gallery->add_option("name", g->gallery, "Gallery name (see kyvadlo list)")->required();
    add_render_options(*gallery, *g);
    g->out.clear();
    gallery->callback([g] {
        const auto names = gallery_names();
        if (std::find(names.begin(), names.end(), g->gallery) == names.end())
            throw value_error("gallery", fmt::format("'{}'", g->gallery), fmt::format("{}", fmt::join(names, ", ")));
        auto files = scenes_of(data_dir() / "scenes" / g->gallery);
        render_args whole = *g;
        if (!g->shard.empty()) {
            // A gallery's shard: a contiguous share of its scenes, each rendered whole.
            const auto s = scene::parse_shard(g->shard);
            const std::size_t n = files.size(), i0 = n * std::size_t(s.index - 1) / std::size_t(s.count),
                              i1 = n * std::size_t(s.index) / std::size_t(s.count);
            files = std::vector<std::string>(files.begin() + long(i0), files.begin() + long(i1));
            whole.shard.clear();
            if (files.empty()) return;
        }
        render_all(files, whole, g->out.empty() ? (fs::path("output") / g->gallery).string() : g->out);
    });

    auto m = std::make_shared<render_args>();
    m->lang.clear();  // the shards'
    auto* merge = app.add_subcommand("merge", "Join the shards of an animation or a flip map (render --shard I/N) into what one render gives; "
                                              "the options come from the shards' manifests");
    merge->add_option("scene", m->gallery, "The scene file")->required();
    merge->add_option("-o,--output", m->out, "The folder holding the shards; the video is written there")->capture_default_str();
    const char* as_rendered = "Default: the shards' (from their manifests); when given, it must be what they were rendered with";
    merge->add_option("--format", m->formats, as_rendered);
    merge->add_option("--style", m->style, as_rendered);
    merge->add_option("--lang", m->lang, as_rendered);
    merge->add_option("--quality", m->quality, as_rendered);
    merge->add_flag("--quiet", m->quiet, "Print nothing but errors");
    merge->callback([m] {
        const scene::shard_options given{m->quality, m->formats, m->style, m->lang};
        scene::parse_options po;
        po.lang = given.lang.empty() ? "cs" : given.lang;
        po.style_override = given.style;
        po.style_dirs = {(data_dir() / "styles").string()};
        scene::scene sc = scene::parse_scene_file(m->gallery, po);
        // The scene's name finds its manifests; their options decide how the scene is read.
        const auto o = scene::shard_options_of(m->out, sc.name, given);
        // A manifest is input like a scene: a style file it names is read only when merge's own
        // command line names it too (a named style comes from the installed styles).
        if (given.style.empty() && o.style.ends_with(".toml"))
            throw usage_error(fmt::format("{}: the shards of '{}' were rendered with --style '{}', a style file; merge reads a style file "
                                          "only when its command line names it: give merge --style with that path",
                                          m->out, sc.name, quote_input(o.style)));
        if ((!o.lang.empty() && o.lang != po.lang) || o.style != po.style_override) {
            po.lang = o.lang.empty() ? "cs" : o.lang;
            po.style_override = o.style;
            sc = scene::parse_scene_file(m->gallery, po);
        }
        const auto t0 = std::chrono::steady_clock::now();
        if (!sc.animation) {
            scene::render_request rr;
            rr.out_dir = m->out;
            rr.formats = parse_formats(o.format);
            const auto rep = scene::merge_figure(sc, rr, o);
            if (!m->quiet)
                for (const auto& f : rep.files) fmt::print("{}  ({} bytes)\n", terminal_safe(f.path), f.bytes);
            return;
        }
        scene::animate_request ar;
        ar.out_dir = m->out;
        ar.format = o.format;
        ar.quality = o.quality;
        const auto path = scene::merge_animation(sc, ar, o);
        if (!m->quiet)
            fmt::print("{}  (merged in {:.2f} s)\n", terminal_safe(path), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    });

    auto* list = app.add_subcommand("list", "List the ready galleries, their scenes, and the styles");
    list->callback([] {
        for (const auto& name : gallery_names()) {
            fmt::print("gallery {}:\n", name);
            for (const auto& f : scenes_of(data_dir() / "scenes" / name)) fmt::print("  {}\n", fs::path(f).stem().string());
        }
        fmt::print("styles:");
        std::vector<std::string> styles;
        for (const auto& f : scenes_of(data_dir() / "styles")) styles.push_back(fs::path(f).stem().string());
        fmt::print(" {}\n", fmt::join(styles, ", "));
    });
}

}  // namespace kyvadlo::cli
