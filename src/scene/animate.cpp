#include "scene/animate.hpp"

#include "render/ticks.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/staged_folder.hpp"
#include "render/background.hpp"
#include "render/draw.hpp"
#include "render/surface.hpp"
#include "render/text.hpp"
#include "render/tile_damage.hpp"
#include "scene/limits.hpp"
#include "scene/page_text.hpp"
#include "scene/plan.hpp"
#include "scene/panels/animation_panel.hpp"
#include "scene/panels/panel_unit.hpp"
#include "sim/models.hpp"
#include "sim/motion_states.hpp"
#include "sim/simulate.hpp"
#include "video/encoder.hpp"
#include "video/pipeline.hpp"
#include "video/rgba_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <map>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

namespace fs = std::filesystem;
using sim::motion;
using sim::motion_states;
using clock_type = std::chrono::steady_clock;

int cores() { return int(std::max(1u, std::thread::hardware_concurrency())); }

double video_time(const video_spec& vs, long long k) { return double(k) * vs.fps_den / vs.fps_num; }

// The simulation time each frame shows.
std::vector<double> frame_times(const video_spec& vs) {
    std::vector<double> times(static_cast<std::size_t>(vs.frames));
    for (long long k = 0; k < vs.frames; ++k) times[std::size_t(k)] = sim_time(vs.clock, video_time(vs, k));
    return times;
}

// The first frame of each frame's trail of `trail` simulation seconds: the earliest frame
// within `trail` of it, to half its simulation step (at speed 1, round(trail * fps) frames back,
// at any speed the frames a faster frame rate would show).
std::vector<long long> trail_starts(const std::vector<double>& times, double trail) {
    std::vector<long long> first(times.size(), 0);
    double step = times.size() > 1 ? times[1] - times[0] : 0;
    for (std::size_t k = 1; k < times.size(); ++k) {
        if (times[k] > times[k - 1]) step = times[k] - times[k - 1];  // a hold keeps the step before it
        const double from = times[k] - trail - 0.5 * step * (1 + 1e-9);
        first[k] = std::lower_bound(times.begin(), times.begin() + long(k) + 1, from) - times.begin();
    }
    return first;
}

// The scene as its frames show it: every text size scaled by one factor so that the smallest
// is video_text_height of the frame's height, and the panels below a strip across the top of the
// frame that holds the time, so that the time is never drawn over a panel's content.
scene for_video(const scene& s, double& strip) {
    scene v = s;
    auto& st = v.style;
    const double smallest = std::min({st.font_size_pt, st.tick_font_size_pt, st.title_font_size_pt});
    const double f = std::max(1.0, st.video_text_height * v.height_pt / smallest);
    st.font_size_pt *= f;
    st.tick_font_size_pt *= f;
    st.title_font_size_pt *= f;
    // A line of tick-font text, with the room a frame-less panel leaves above and below its
    // plot (0.85 of the tick font) and half the gap to the panels below.
    const double inner = v.height_pt - 2 * st.margin_pt;
    // The overlays' text: overlay_text_height is the height of its digits on the frame.
    st.overlay_font_size_pt = st.overlay_text_height * v.height_pt / render::digit_height(st.font_family, 1.0);
    // At most a fifth of the frame: on a frame too small for its text the time is left out.
    const bool time_shown = v.video.show_time || v.video.show_speed;
    strip = time_shown ? std::min(0.2, (2.15 * st.overlay_font_size_pt + 0.5 * st.panel_gap_pt) / inner) : 0.0;
    for (auto& p : v.panels) {
        p.position[1] = strip + (1 - strip) * p.position[1];
        p.position[3] *= 1 - strip;
    }
    return v;
}

// An animation planned: its frame times, each panel's plan, and the states of every motion,
// computed as the frames ask for them.
struct animation {
    double time_strip = 0;  // the time's strip, a fraction of the frame's height within the margins
    const scene sc;
    std::vector<double> times;
    std::vector<panel_plan> plans;
    std::vector<std::vector<long long>> trail_first;  // each plan's trail_starts
    std::unique_ptr<motion_states> states;
    long long trail_frames = 0;  // the longest trail, frames

    // `lag`: how many frames rendering workers can be apart; `threads` integrate the motions.
    animation(const scene& s, long long lag, int threads);

private:
    void fit_rigs(const std::vector<motion>& motions, const sim::integrate_options& o, int threads);
};

// The rig panels (kinds with fit and reach): each one's drawing area, and the box its bobs
// reach over the whole video, its motions computed once through before the frames (as the
// frames will have them), so that one scale, fixed for the video, fits what the motion attains.
void animation::fit_rigs(const std::vector<motion>& motions, const sim::integrate_options& o, int threads) {
    std::vector<motion> rig_motions;
    std::vector<std::size_t> offset(plans.size());
    for (std::size_t i = 0; i < plans.size(); ++i) {
        auto& pp = plans[i];
        const auto& unit = *pp.spec->unit;
        if (!unit.reach) continue;
        unit.fit(sc, pp, motions);
        offset[i] = rig_motions.size();
        rig_motions.insert(rig_motions.end(), motions.begin() + long(pp.first_motion), motions.begin() + long(pp.first_motion + pp.motion_count));
    }
    if (rig_motions.empty()) return;
    std::vector<std::array<double, 4>> box(plans.size(), std::array<double, 4>{0, 0, 0, 0});
    motion_states through(std::move(rig_motions), times, o, 0, threads);
    for (long long k = 0; k < sc.video.frames; ++k) {
        const auto now = through.get(k, k).at(k);
        for (std::size_t i = 0; i < plans.size(); ++i) {
            const auto& pp = plans[i];
            if (!pp.spec->unit->reach) continue;
            for (std::size_t m = 0; m < pp.motion_count; ++m) pp.spec->unit->reach(pp, now(offset[i] + m), box[i]);
        }
    }
    for (std::size_t i = 0; i < plans.size(); ++i) plans[i].box = box[i];
}

animation::animation(const scene& s, long long lag, int threads) : sc(for_video(s, time_strip)), times(frame_times(s.video)) {
    std::vector<motion> motions;
    std::map<std::array<double, 10>, std::size_t> colour_of;  // palette colours by model and start
    for (const auto& p : sc.panels) {
        const auto& unit = *p.unit;
        panel_plan pp;
        pp.spec = &p;
        // Every animation panel's keys derive from motion_options (the parser refuses others in a video).
        const auto& mo = p.options<motion_options>();
        trail_first.push_back(trail_starts(times, mo.trail));
        // Only trails that are drawn keep states alive.
        if (unit.keeps_trail && unit.keeps_trail(p))
            for (std::size_t k = 0; k < times.size(); ++k) trail_frames = std::max(trail_frames, static_cast<long long>(k) - trail_first.back()[k]);
        pp.m = sc.model;
        if (mo.model_kind) {
            pp.m.kind = *mo.model_kind;
            if (!pp.m.is_damped()) pp.m.c = 0;
        }
        pp.show_parameters = sc.video.show_parameters;
        pp.show_energy = sc.video.show_energy;
        pp.lang = sc.lang;
        if (unit.plan) unit.plan(sc, times, pp, motions);
        pp.first_motion = plans.empty() ? 0 : plans.back().first_motion + plans.back().motion_count;
        pp.motion_count = motions.size() - pp.first_motion;
        pp.reach = pp.m.is_double() ? pp.m.l1 + pp.m.l2 : pp.m.l;
        if (mo.fan_count == 0 && mo.cloud_count == 0)
            for (std::size_t i = pp.first_motion; i < motions.size(); ++i) {
                const auto& x = motions[i];
                // A sweep (at_frame) is a motion of its own.
                const std::array<double, 10> key{double(x.m.kind), x.m.l, x.m.g, x.m.c, x.m.l1, x.m.l2, x.start[0], x.start[1], x.start[2],
                                                 x.at_frame ? double(i) + 0.5 : x.start[3]};
                pp.colours.push_back(colour_of.emplace(key, colour_of.size()).first->second);
            }
        plans.push_back(std::move(pp));
    }
    // Only as accurate as a frame can show: a local tolerance of a thousandth of a pixel on the
    // finest panel (the global error of a regular motion stays well under a hundredth), never
    // looser than 1e-6 nor tighter than 1e-12. The double pendulum keeps 1e-10: its chaos
    // amplifies any error, and the tighter the start, the longer the picture stays true.
    sim::integrate_options o;
    o.estimate_error = false;
    const double ppr = pixels_per_radian(sc);
    o.tol = sc.model.is_double() || ppr <= 0 ? 1e-10 : std::clamp(1e-3 / ppr, 1e-12, 1e-6);
    fit_rigs(motions, o, threads);
    states = std::make_unique<motion_states>(std::move(motions), times, o, trail_frames + lag, threads);
    // What does not move, while the states' thread prepares the motions.
    for (auto& pp : plans)
        if (const auto& unit = *pp.spec->unit; unit.prepare) unit.prepare(pp);
}

// Which of a frame's layers to describe: all of them; the moving ones alone (a worker draws the
// rest from the cached background); or all for the fixed ones' sake (the background's), the
// moving ones from the motions' starts instead of their states, which need not be computed yet.
enum class frame_part { whole, moving, fixed };

// The strip across the top of frame k: the simulation time and, when asked, the speed.
render::panel time_strip(const animation& an, long long k) {
    const scene& sc = an.sc;
    render::panel strip;
    strip.height = an.time_strip;
    strip.frame = false;
    strip.x = {0, 1, render::axis_scale::linear, render::tick_kind::automatic, ""};
    strip.y = {0, 1, render::axis_scale::linear, render::tick_kind::automatic, ""};
    render::text_layer t;
    t.at = {0, 0.5};
    t.anchor_x = 0;
    t.anchor_y = 0.5;
    t.size_pt = sc.style.overlay_font_size_pt;
    std::vector<std::string> parts;
    if (sc.video.show_time) parts.push_back(fmt::format("<i>t</i> = {:.2f} s", an.times[std::size_t(k)]));
    if (sc.video.show_speed) parts.push_back(fmt::format("×{:.3g}", speed_at(sc.video.clock, video_time(sc.video, k))));
    t.markup = render::figure_number(fmt::format("{}", fmt::join(parts, "   ")), render::decimal_of(sc.style));
    strip.layers.emplace_back(std::move(t), true);
    return strip;
}

// Frame k described: each panel's still layers and its moving ones (render::layer::moving).
render::figure frame(const animation& an, long long k, frame_part part = frame_part::whole) {
    const scene& sc = an.sc;
    const auto& times = an.times;
    const bool fixed = part != frame_part::moving;
    const motion_states::window xs = part == frame_part::fixed && k == 0 ? an.states->starts()
                                                                         : an.states->get(std::max(0LL, k - an.trail_frames), k);
    render::figure fig;
    fig.width_pt = sc.width_pt;
    fig.height_pt = sc.height_pt;
    for (std::size_t i = 0; i < an.plans.size(); ++i) {
        const panel_plan& pp = an.plans[i];
        const panel_spec& p = *pp.spec;
        render::panel out;
        out.left = p.position[0];
        out.top = p.position[1];
        out.width = p.position[2];
        out.height = p.position[3];
        out.title = pp.note.empty() ? p.title : p.title + "\n" + pp.note;
        const frame_view f{sc, times, k, an.trail_first[i][std::size_t(k)], fixed, xs};
        p.unit->draw_frame(f, pp, out);
        if (fixed) panels::add_annotations(p, out, fig);  // still: drawn with the background
        fig.panels.push_back(std::move(out));
    }
    // The time (and the speed), at the left of its strip across the top.
    if (an.time_strip > 0) fig.panels.push_back(time_strip(an, k));
    // Page texts: the still ones with the background, the timed ones (and the title card) per frame.
    if (part != frame_part::moving) add_fixed_page(sc, fig);
    if (part != frame_part::fixed) add_timed_page(sc, video_time(sc.video, k), fig);
    return fig;
}

using render::frame_canvas;

// What does not move, drawn once (render::cached_background): frame k is then the background
// with frame k's moving layers drawn over it. Only the tiles the canvas's previous frame drew on
// are restored, and only the tiles frame k draws on (and those the reused yuv buffer's earlier
// frame drew on) are converted.
class fixed_background {
public:
    explicit fixed_background(const animation& an) : cached_(an.sc.video.width, an.sc.video.height, with_title_card(an), an.sc.style) {}

    // Frame k onto the canvas (of the video's size); its `drawn` boxes become frame k's.
    void draw(frame_canvas& c, const animation& an, long long k) const { cached_.draw(c, frame(an, k, frame_part::moving), an.sc.style, k); }

    // The canvas's frame into `f`: whole when its picture is new, not at all when both are of
    // the opaque title card, else only where its own earlier frame or this one differ from the
    // background.
    static void convert(const frame_canvas& c, video::reused_frame& f) {
        const auto [data, stride, w, h] = c.pixels();
        video::yuv_frame& pic = f.picture;
        if (pic.width != w || pic.height != h || pic.y.size() != std::size_t(w) * std::size_t(h)) {
            video::bgra_to_yuv420(data, stride, w, h, pic);
        } else if (c.cover_only && f.cover_only) {
            // The same pixels as the picture's: nothing to convert.
        } else {
            render::tile_damage tiles(w, h);
            for (const auto& b : f.painted) tiles.mark(b);
            for (const auto& b : c.drawn) tiles.mark(b);
            video::bgra_to_yuv420_boxes(data, stride, w, h, tiles.runs(), pic);
        }
        f.painted = c.drawn;
        f.cover_only = c.cover_only;
    }

private:
    // The background's frame, with the title card as every frame that shows it has it (its
    // alpha aside), so that the card is drawn once.
    static render::figure with_title_card(const animation& an) {
        render::figure fig = frame(an, 0, frame_part::fixed);
        render::figure card;
        add_timed_page(an.sc, 0, card);
        fig.cover = std::move(card.cover);
        return fig;
    }

    render::cached_background cached_;
};

// The canvas's pixels (Cairo's ARGB32: B, G, R, A bytes on little-endian; opaque, so not
// premultiplied in effect) as tightly packed RGBA.
void to_rgba(const frame_canvas& c, std::vector<std::uint8_t>& out) {
    const auto [data, stride, w, h] = c.pixels();
    out.resize(std::size_t(w) * std::size_t(h) * 4);
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* src = data + std::size_t(y) * std::size_t(stride);
        std::uint8_t* dst = out.data() + std::size_t(y) * std::size_t(w) * 4;
        for (int x = 0; x < w; ++x, src += 4, dst += 4) {
            dst[0] = src[2];
            dst[1] = src[1];
            dst[2] = src[0];
            dst[3] = 255;
        }
    }
}

}  // namespace

std::vector<video::yuv_frame> render_frames(const scene& sc, long long count) {
    const animation an(sc, 0, cores());
    const fixed_background background(an);
    std::vector<video::yuv_frame> out(std::size_t(std::min(count, sc.video.frames)));
    // Drawn as a pipeline's worker draws them: one canvas, and yuv buffers reused in turn (three
    // of them, so that a buffer comes back holding a frame other than the canvas's last).
    frame_canvas c(sc.video.width, sc.video.height);
    std::array<video::reused_frame, 3> buffers;
    for (std::size_t k = 0; k < out.size(); ++k) {
        background.draw(c, an, static_cast<long long>(k));
        auto& f = buffers[k % buffers.size()];
        fixed_background::convert(c, f);
        out[k] = f.picture;
    }
    return out;
}

void compute_animation_states(const scene& sc) {
    const animation an(sc, 0, cores());
    for (long long k = 0; k < sc.video.frames; ++k) (void)an.states->get(k, k);
}

std::vector<std::string> render_animation_frames(const scene& sc, const std::vector<long long>& ks, double scale) {
    for (long long k : ks)
        if (k < 0 || k >= sc.video.frames) throw usage_error(fmt::format("frame {}: the animation has {} frames", k, sc.video.frames));
    const animation an(sc, 0, cores());
    // In order of frame (the states are computed forwards), each drawn in one go: the same
    // pixels as the cached background with the moving parts over it.
    std::vector<std::size_t> order(ks.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ks[a] < ks[b]; });
    std::vector<std::string> out(ks.size());
    for (std::size_t i : order) {
        const render::figure fig = frame(an, ks[i]);
        out[i] = render::figure_bytes(render::format::png, {sc.width_pt, sc.height_pt, 72.0 * scale, sc.title}, fig, an.sc.style);
    }
    return out;
}

frame_description describe_frame(const scene& sc, long long k) {
    if (k < 0 || k >= sc.video.frames) throw usage_error(fmt::format("frame {}: the animation has {} frames", k, sc.video.frames));
    const animation an(sc, 0, cores());
    return {frame(an, k), an.sc.style};
}

video::encoder_options encoder_settings(const scene& sc, const animate_request& req, std::string& format) {
    const auto& vs = sc.video;
    format = req.format.empty() ? vs.format : req.format;
    video::encoder_options eo;
    eo.width = vs.width;
    eo.height = vs.height;
    eo.fps_num = vs.fps_num;
    eo.fps_den = vs.fps_den;
    eo.crf = vs.crf;
    eo.preset = vs.preset;
    if (req.quality == "draft") {
        eo.crf = 28;
        eo.preset = "ultrafast";
    }
    if (req.lossless && format != "png") {  // a shard's intermediate: the merge decodes exactly these frames
        eo.crf = 0;
        eo.preset = "ultrafast";
        format = "mp4";
    }
    eo.format = format == "webm" ? video::container::webm : video::container::mp4;
    return eo;
}

bool is_image_animation(const std::string& format) { return format == "gif" || format == "webp"; }

video::rgba_options image_animation_settings(const scene& sc, const animate_request& req, const std::string& format) {
    const auto& vs = sc.video;
    video::rgba_options o;
    o.width = vs.width;
    o.height = vs.height;
    o.fps_num = vs.fps_num;
    o.fps_den = vs.fps_den;
    // A shard's part is lossless WebP, whatever the output: the merge decodes exactly the drawn pixels.
    o.format = req.lossless              ? video::image_animation::webp_lossless
               : format == "gif"         ? video::image_animation::gif
               : vs.webp == "lossy"      ? video::image_animation::webp_lossy
                                         : video::image_animation::webp_lossless;
    o.webp_quality = req.quality == "draft" ? 75.f : 90.f;
    return o;
}

animate_report render_animation(const scene& sc, const animate_request& req) {
    const auto t0 = clock_type::now();
    animate_report rep;
    const auto& vs = sc.video;
    if (double(vs.frames) > max_frames_ceiling)  // parsing refuses more; a scene built in code is checked here
        throw usage_error(fmt::format("{}: {} frames: allowed: at most {:.0f}", sc.file, vs.frames, max_frames_ceiling));
    const long long first = req.first_frame, end = req.end_frame < 0 ? vs.frames : req.end_frame;
    if (first < 0 || end > vs.frames || first >= end)
        throw usage_error(fmt::format("{}: frames {} to {}: the animation has frames 0 to {}", sc.file, first, end - 1, vs.frames - 1));
    const long long n = end - first;  // frames this render writes
    const int workers = req.workers > 0 ? req.workers : cores();  // at most
    // Frames the workers may finish ahead of the encoder: one for each worker running is enough
    // for the encoder never to wait on a worker that could have drawn ahead; more would only
    // hold more frames in memory. At most:
    const long long capacity = workers;
    // Frame times exactly k * den / num; the workers can be capacity + workers frames apart.
    const animation an(sc, capacity + workers, cores());
    const fixed_background background(an);
    rep.warnings = frame(an, 0, frame_part::fixed).warnings;
    // What --plan warns of (a segment the video never reaches, a text in a hold), said by the
    // render too.
    for (const auto& w : plan_of(sc, req.quality).warnings) rep.warnings.push_back(fmt::format("{}: {}", sc.file, w));

    std::string format;
    const video::encoder_options eo = encoder_settings(sc, req, format);
    if (req.lossless && is_image_animation(req.format.empty() ? vs.format : req.format)) format = "webp";
    create_output_folder(req.out_dir);
    const bool png = format == "png";
    rep.path = (fs::path(req.out_dir) / (!req.file_name.empty() ? req.file_name : png ? sc.name : fmt::format("{}.{}", sc.name, format))).string();
    std::unique_ptr<video::encoder> enc;
    std::unique_ptr<video::rgba_writer> image;  // GIF or WebP: takes the drawn pixels
    std::unique_ptr<staged_folder> frames;  // a PNG sequence appears whole or not at all
    const bool rgba = is_image_animation(format);
    if (png) frames = std::make_unique<staged_folder>(rep.path);
    else if (rgba) {
        const auto io = image_animation_settings(sc, req, format);
        image = io.format == video::image_animation::gif ? video::make_gif_writer(rep.path, io) : video::make_webp_writer(rep.path, io);
    } else
        enc = std::make_unique<video::encoder>(rep.path, eo);

    // libx264 uses both cores of a small machine, and a frame often costs less to draw than to
    // encode: start with one worker (all of them when asked for a number, or for PNG frames);
    // the pipeline adds workers while the encoder waits.
    video::pipeline_options po;
    po.first = first;
    po.end = end;
    po.max_workers = workers;
    po.first_workers = req.workers > 0 || png ? workers : 1;
    if (req.progress)
        po.progress = [&](long long done, long long total) {
            if (done % 10 == 0 || done == total) req.progress(done, total, std::chrono::duration<double>(clock_type::now() - t0).count());
        };
    // A worker's own canvas, drawn over the background; a PNG frame is written by the worker.
    std::atomic<std::size_t> png_bytes{0};
    const auto make_worker = [&]() -> video::draw_frame {
        auto c = std::make_shared<frame_canvas>(vs.width, vs.height);
        return [&, c](long long k, video::reused_frame& f) {
            background.draw(*c, an, k);
            if (png) {
                const std::string bytes = render::encode_png(c->surface);
                png_bytes += bytes.size();
                frames->write(fmt::format("frame-{:06d}.png", k), bytes);
            } else if (rgba)
                to_rgba(*c, f.rgba);
            else
                fixed_background::convert(*c, f);
        };
    };
    // On a failure the encoder's (or folder's) destructor removes the temporary output.
    const int used = video::run_pipeline(po, make_worker, [&](video::reused_frame& f) {
        if (enc) enc->write(f.picture);
        if (image) image->write(f.rgba.data());
    });
    throw_if_interrupted();                         // a signal after the last frame still discards the output
    if (enc) {
        enc->finish();
        rep.bytes = enc->bytes_written();
    }
    if (image) {
        image->finish();
        rep.bytes = std::size_t(image->bytes_written());
    }
    if (frames) {
        frames->commit();
        rep.bytes = png_bytes;
    }
    rep.frames = n;
    rep.workers = used;
    rep.sim_seconds = an.states->seconds();
    rep.seconds = std::chrono::duration<double>(clock_type::now() - t0).count();
    return rep;
}

}  // namespace kyvadlo::scene
