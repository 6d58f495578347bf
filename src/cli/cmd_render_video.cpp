// kyvadlo render's and gallery's animations and shards, and kyvadlo merge: the part of the scene
// commands that needs the encoding stage (libav), linked only by kyvadlo-full.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/render_args.hpp"
#include "cli/warnings.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "scene/animate.hpp"
#include "cli/scene_options.hpp"
#include "scene/render_batch.hpp"
#include "scene/shards.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include <fmt/format.h>

namespace kyvadlo::cli {

namespace {

void progress_line(long long done, long long total, double seconds) {
    const double fps = double(done) / std::max(1e-9, seconds);
    const int width = 30, filled = int(width * done / std::max(1LL, total));
    std::fprintf(stderr, "\r[%.*s%*s] %lld/%lld frames, %.0f fps, %.0f s left ", filled, "##############################",
                 width - filled, "", done, total, fps, double(total - done) / std::max(1e-9, fps));
    std::fflush(stderr);
}

// Runs `render` with a progress line on a terminal (not with --quiet), ended by a newline when
// the render ends, however it ends.
template <class F>
auto with_progress(const render_args& a, scene::animate_request& ar, F render) {
    bool shown = false;
    if (!a.quiet && ::isatty(2))
        ar.progress = [&shown](long long done, long long total, double seconds) {
            progress_line(done, total, seconds);
            shown = true;
        };
    const struct end_line {
        const bool& shown;
        ~end_line() {
            if (shown) std::fputs("\n", stderr);
        }
    } end{shown};
    return render();
}

void render_video(std::vector<scene::scene>& scenes, const std::vector<scene::scene>& animations, const render_args& a, const std::string& out_dir) {
    // png is both: a figure's PNG and an animation's numbered frames (render_all checked the pair).
    const bool video_format = scene::is_animation_format(a.formats);
    const auto shard = a.shard.empty() ? std::optional<scene::shard_id>{} : scene::parse_shard(a.shard);
    if (shard) {
        // Figures with flip maps: bands of rows (render_figure_shard refuses any other figure).
        for (const auto& sc : scenes) {
            const auto path = scene::render_figure_shard(sc, out_dir, *shard, {a.quality, a.formats, a.style, a.lang, a.sets});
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
        if (shard) {
            const auto path = with_progress(a, ar, [&] { return scene::render_animation_shard(sc, ar, *shard, {a.quality, ar.format, a.style, a.lang, a.sets}); });
            if (!a.quiet) fmt::print("{}  (shard {} of {}; join with: kyvadlo merge {} -o {})\n", terminal_safe(path), shard->index, shard->count,
                                  terminal_safe(sc.file), terminal_safe(out_dir));
            continue;
        }
        const auto rep = with_progress(a, ar, [&] { return scene::render_animation(sc, ar); });
        for (const auto& w : rep.warnings) print_warning(w);
        if (!a.quiet)
            fmt::print("{}  ({} frames, {} bytes; trajectories in {:.1f} ms; {:.2f} s, {:.0f} frames/s, {} drawing thread{})\n", terminal_safe(rep.path),
                       rep.frames, rep.bytes, 1e3 * rep.sim_seconds, rep.seconds, double(rep.frames) / rep.seconds, rep.workers,
                       rep.workers == 1 ? "" : "s");
    }
}

void add_merge_command(CLI::App& app) {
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
    add_set_option(*merge, m->sets, "KEY=VALUE, any number of times. Default: the shards'; when given, every --set the shards were rendered with, "
                                    "in order (needed only to find shards whose --set gave [scene] name)");
    merge->add_flag("--quiet", m->quiet, "Print nothing but errors");
    merge->callback([m] {
        const scene::shard_options given{m->quality, m->formats, m->style, m->lang, m->sets};
        scene::parse_options po = scene_options(given.lang.empty() ? "cs" : given.lang, given.style);
        po.sets = given.sets;
        scene::scene sc = scene::parse_scene_file(m->gallery, po);
        // The scene's name finds its manifests; their options decide how the scene is read.
        const auto o = scene::shard_options_of(m->out, sc.name, given);
        // A manifest is input like a scene: a style file it names is read only when merge's own
        // command line names it too (a named style comes from the installed styles).
        if (given.style.empty() && o.style.ends_with(".toml"))
            throw usage_error(fmt::format("{}: the shards of '{}' were rendered with --style '{}', a style file; merge reads a style file "
                                          "only when its command line names it: give merge --style with that path",
                                          m->out, sc.name, quote_input(o.style)));
        if ((!o.lang.empty() && o.lang != po.lang) || o.style != po.style_override || o.sets != po.sets) {
            po.lang = o.lang.empty() ? "cs" : o.lang;
            po.style_override = o.style;
            po.sets = o.sets;
            sc = scene::parse_scene_file(m->gallery, po);
        }
        const auto t0 = std::chrono::steady_clock::now();
        if (!sc.animation) {
            scene::render_request rr;
            rr.out_dir = m->out;
            rr.formats = scene::parse_format_list(o.format);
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
}

}  // namespace

video_part full_video_part() { return {.hand_over = nullptr, .render = render_video, .add_merge = add_merge_command}; }

}  // namespace kyvadlo::cli
