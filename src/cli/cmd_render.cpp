// kyvadlo render | gallery | list: scenes to figures. Animations and shards go through the
// video_part (render_args.hpp), so that this file links no encoding stage.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/render_args.hpp"
#include "cli/warnings.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/quote.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene.hpp"
#include "scene/shard_id.hpp"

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
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::cli {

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

namespace {

namespace fs = std::filesystem;

void render_all(const std::vector<std::string>& files, const render_args& a, const std::string& out_dir, const video_part& video) {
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
    std::vector<std::string> warnings;  // printed once the executable that renders is known
    auto print_warnings = [&] {
        for (const auto& w : warnings) print_warning(w);
    };
    try {
        for (const auto& f : files) {
            auto sc = scene::parse_scene_file(f, po);
            for (const auto& p : sc.panels) warnings.insert(warnings.end(), p.warnings.begin(), p.warnings.end());
            (sc.animation ? animations : scenes).push_back(std::move(sc));
        }
    } catch (...) {
        print_warnings();  // the scenes before the bad one, as they were read
        throw;
    }
    const bool needs_video = !animations.empty() || !a.shard.empty();
    if (needs_video && video.hand_over) video.hand_over();
    print_warnings();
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
    if (needs_video) {
        if (!video.render) throw std::logic_error("render: no encoding stage for animations and shards");
        video.render(scenes, animations, a, out_dir);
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
        for (const auto& w : j.report.warnings) print_warning(w);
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
    sub.add_flag("--strict", a.strict, "Exit with status 1 when a warning was printed (for CI); the outputs are still written");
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

void add_render_commands(CLI::App& app, const video_part& video) {
    auto a = std::make_shared<render_args>();
    auto* render = app.add_subcommand("render", "Render scene files (TOML) to SVG, PDF, PNG, PS or EPS");
    render->add_option("scenes", a->scenes, "Scene files")->required();
    add_render_options(*render, *a);
    render->callback([a, video] {
        render_all(a->scenes, *a, a->out, video);
        finish_strict(a->strict);
    });

    auto g = std::make_shared<render_args>();
    auto* gallery = app.add_subcommand("gallery", "Render a ready set of scenes (scenes/NAME/) into output/NAME/");
    gallery->add_option("name", g->gallery, "Gallery name (see kyvadlo list)")->required();
    add_render_options(*gallery, *g);
    g->out.clear();
    gallery->callback([g, video] {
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
        render_all(files, whole, g->out.empty() ? (fs::path("output") / g->gallery).string() : g->out, video);
        finish_strict(g->strict);
    });

    if (video.add_merge) video.add_merge(app);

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
