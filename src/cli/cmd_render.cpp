// kyvadlo render | gallery: scenes to figures. Animations and shards go through the
// video_part (render_args.hpp), so that this file links no encoding stage.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/ready_scenes.hpp"
#include "cli/render_args.hpp"
#include "cli/scene_options.hpp"
#include "cli/warnings.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "scene/plan.hpp"
#include "scene/render_batch.hpp"
#include "scene/scene.hpp"
#include "scene/shard_id.hpp"

#include <algorithm>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::cli {

void add_set_option(CLI::App& sub, std::vector<std::string>& sets, const std::string& help) {
    sub.add_option("--set", sets,
                   !help.empty() ? help
                                 : "KEY=VALUE: set a scene key (video.size=[1280,720], 'scene.title=\"Fan\"', panel.2.title=..., "
                                   "an array of tables indexed from 1), checked as in the file and located as --set N; any number of times")
        ->type_size(1)
        ->allow_extra_args(false);
}

namespace {

namespace fs = std::filesystem;

void print_warnings(const std::vector<std::string>& warnings) {
    for (const auto& w : warnings) print_warning(w);
}

// --plan: the timeline of each animation and the estimate of its render; nothing is drawn or
// written (the figure executable prints it: no encoding stage is needed).
void print_plans(const std::vector<scene::scene>& figures, const std::vector<scene::scene>& animations, const render_args& a) {
    if (!a.shard.empty()) throw usage_error("--plan prints the whole video's plan: give it without --shard");
    for (const auto& sc : figures)
        fmt::print("{}: a figure ({:.0f} x {:.0f} pt at {:g} dpi): no timeline to plan\n", terminal_safe(sc.file), sc.width_pt, sc.height_pt, sc.dpi);
    for (const auto& sc : animations) {
        const auto p = scene::plan_of(sc, a.quality);
        fmt::print("{}", terminal_safe(scene::format_plan(sc, p)));
        for (const auto& w : p.warnings) fmt::print("warning: {}\n", terminal_safe(w));
    }
}

void render_all(const std::vector<std::string>& files, const render_args& a, const std::string& out_dir, const video_part& video) {
    scene::parse_options po = scene_options(a.lang, a.style);
    po.dpi = a.dpi;
    po.limits = a.limits;
    po.data_root = a.data_root;
    po.sets = a.sets;
    if (!a.quality.empty() && a.quality != "draft" && a.quality != "final")
        throw value_error("--quality", fmt::format("'{}'", a.quality), "draft, final");
    // Warnings are printed once the executable that renders is known (a hand-over runs this again).
    std::vector<std::string> warnings;
    scene::batch b;
    try {
        b = scene::parse_batch(files, po, warnings);
    } catch (...) {
        print_warnings(warnings);  // the scenes before the bad one, as they were read
        throw;
    }
    if (a.plan) {
        print_warnings(warnings);
        print_plans(b.figures, b.animations, a);
        return;
    }
    const bool needs_video = !b.animations.empty() || !a.shard.empty();
    if (needs_video && video.hand_over) video.hand_over();
    print_warnings(warnings);
    scene::check_output_names(b, out_dir);
    const auto formats = scene::select_formats(b, a.formats);
    if (needs_video) {
        if (!video.render) throw std::logic_error("render: no encoding stage for animations and shards");
        video.render(b.figures, b.animations, a, out_dir);
    }
    if (b.figures.empty()) return;
    scene::render_request req;
    req.out_dir = out_dir;
    req.formats = formats.figures;
    const auto done = scene::render_figures(b.figures, req, a.threads);
    for (const auto& r : done.reports) {
        print_warnings(r.warnings);
        for (const auto& n : r.notes) fmt::print(stderr, "note: {}\n", terminal_safe(n));
    }
    if (a.quiet) return;
    std::size_t n_files = 0;
    for (const auto& r : done.reports)
        for (const auto& f : r.files) {
            ++n_files;
            fmt::print("{}  ({} bytes; computed in {:.1f} ms, drawn and encoded in {:.1f} ms for all formats)\n", terminal_safe(f.path), f.bytes,
                       1e3 * r.build_seconds, 1e3 * r.draw_seconds);
        }
    fmt::print("{} scene(s), {} file(s) in {:.2f} s on {} thread(s)\n", b.figures.size(), n_files, done.seconds, done.threads);
}

void add_render_options(CLI::App& sub, render_args& a) {
    sub.add_option("-o,--output", a.out, "Output folder (created if missing)")->capture_default_str();
    sub.add_option("--format", a.formats, "Figures: svg,pdf,png,ps,eps (comma-separated); animations: mp4, webm, gif, webp or png (frames). Default: the scene's");
    sub.add_option("--style", a.style, "Style name (styles/NAME.toml) or the path of any .toml file, instead of the scene's");
    sub.add_option("--lang", a.lang, "Language of the labels: cs or en")->capture_default_str();
    sub.add_flag("--quiet", a.quiet, "Print nothing but errors");
    sub.add_flag("--plan", a.plan, "Animations: print the video-time map (title card, segments, texts), the frame count and an estimate of "
                                   "the render's time and peak memory; draw and write nothing");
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
    add_set_option(sub, a.sets);
    sub.add_option("--threads", a.threads, "Worker threads (default: one per core); the output is the same for any count")
        ->check(CLI::Range(1, 256));
}

}  // namespace

void add_render_commands(CLI::App& app, const video_part& video) {
    auto a = std::make_shared<render_args>();
    auto* render = app.add_subcommand("render", "Render scene files (TOML): figures to SVG, PDF, PNG, PS or EPS, animations to MP4, WebM, GIF, animated WebP or PNG frames");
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
            files = scene::shard_of_files(files, s.index, s.count);
            whole.shard.clear();
            if (files.empty()) return;
        }
        render_all(files, whole, g->out.empty() ? (fs::path("output") / g->gallery).string() : g->out, video);
        finish_strict(g->strict);
    });

    if (video.add_merge) video.add_merge(app);
}

}  // namespace kyvadlo::cli
