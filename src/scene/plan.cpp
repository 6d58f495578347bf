#include "scene/plan.hpp"

#include "core/quote.hpp"
#include "scene/timeline.hpp"
#include "scene/video_timing.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

// docs/performance.md, "Video against the encoder's ceiling": the nine teaching scenes, whole,
// at 1920x1080, 60 fps, on the 2-core machine, final (CRF 20, veryfast) 100.1 to 200.6
// frames/s, draft (CRF 28, ultrafast) 175.4 to 459.7 frames/s. As megapixels a second, so that they scale with
// the frame's size (drawing, conversion and encoding all go by the pixel).
constexpr double mpx_1080p = 1920.0 * 1080.0 / 1e6;
constexpr double final_mpx_low = 100.1 * mpx_1080p, final_mpx_high = 200.6 * mpx_1080p;
constexpr double draft_mpx_low = 175.4 * mpx_1080p, draft_mpx_high = 459.7 * mpx_1080p;
// docs/performance.md, "Memory": the largest peak of the teaching scenes, 337 MB at 1080p and
// 1016 MB at 4K (most of it libx264's lookahead, which holds frames): the line through both.
constexpr double mpx_4k = 3840.0 * 2160.0 / 1e6;
constexpr double mb_per_mpx = (1016.0 - 337.0) / (mpx_4k - mpx_1080p);
constexpr double mb_base = 337.0 - mb_per_mpx * mpx_1080p;

plan_estimate estimate_of(const scene& sc, const std::string& quality) {
    const auto& vs = sc.video;
    const double mpx = double(vs.width) * double(vs.height) / 1e6, work = mpx * double(vs.frames);
    const bool draft = quality == "draft";
    plan_estimate e;
    e.seconds_low = work / (draft ? draft_mpx_high : final_mpx_high);
    e.seconds_high = work / (draft ? draft_mpx_low : final_mpx_low);
    e.peak_mb = mb_base + mb_per_mpx * mpx;
    e.measured_preset = draft || vs.preset == "veryfast" || vs.format == "png";
    return e;
}

std::string seconds(double s) { return fmt::format("{:.3f}", s); }

}  // namespace

plan plan_of(const scene& sc, const std::string& quality) {
    const auto& vs = sc.video;
    plan p;
    p.duration = video_seconds(vs);
    p.frames = vs.frames;
    p.title_card = vs.title_card;
    p.title_fade = std::min(1.0, 0.25 * vs.title_card);  // as page_text.cpp draws it
    // The stretches: each segment, then the scene's speed up to the end; cut where the video ends.
    const auto& tl = vs.clock;
    double v0 = 0, s = 0;
    std::size_t index = 0;
    for (const auto& seg : tl.segments) {
        ++index;
        plan_row r;
        r.what = fmt::format("[[video.segment]] {}", index);
        r.video_from = v0;
        r.sim_from = s;
        if (seg.hold > 0) {
            r.speed = 0;
            r.video_to = v0 + seg.hold;
            r.sim_to = s;
        } else {
            r.speed = seg.speed;
            r.video_to = v0 + (seg.until - s) / seg.speed;
            r.sim_to = seg.until;
        }
        if (r.video_to > p.duration + 1e-9) {
            if (seg.hold > 0)
                p.warnings.push_back(fmt::format("[[video.segment]] {}: the hold of {:g} s is cut to {:g} s: the video ends at {:g} s", index,
                                                 seg.hold, p.duration - v0, p.duration));
            else
                p.warnings.push_back(fmt::format("[[video.segment]] {}: until = {:g} s is never reached: the video ends at {:g} s, at {:g} s of "
                                                 "simulation (a longer duration or a higher speed reaches it)",
                                                 index, seg.until, p.duration, sim_time(tl, p.duration)));
            r.video_to = p.duration;
            r.sim_to = sim_time(tl, p.duration);
        }
        p.rows.push_back(r);
        v0 = r.video_to;
        s = r.sim_to;
        if (v0 >= p.duration - 1e-9) break;
    }
    if (v0 < p.duration - 1e-9)
        p.rows.push_back({tl.segments.empty() ? "the whole video" : "after the segments", v0, p.duration, s, sim_time(tl, p.duration), tl.speed});
    index = 0;
    for (const auto& t : sc.texts) {
        ++index;
        if (!t.timed) continue;
        p.texts.push_back({index, t.item.markup, t.at, t.until, t.fade_in, t.fade_out});
        // A text that appears during a still is read over a picture that does not move; often
        // meant for the motion after it.
        for (const auto& r : p.rows)
            if (r.speed == 0 && t.at >= r.video_from && t.at < r.video_to)
                p.warnings.push_back(fmt::format("[[text]] {}: at = {:g} s starts in the hold of {} ({:g} to {:g} s of video)", index, t.at,
                                                 r.what, r.video_from, r.video_to));
        if (vs.title_card > 0 && t.at < vs.title_card)
            p.warnings.push_back(fmt::format("[[text]] {}: at = {:g} s starts under the title card (0 to {:g} s), which covers it", index, t.at,
                                             vs.title_card));
    }
    p.estimate = estimate_of(sc, quality);
    return p;
}

std::string format_plan(const scene& sc, const plan& p) {
    const auto& vs = sc.video;
    std::string o = fmt::format("{}: {} x {} px, {:g} frames/s, {} s of video, {} frames\n", sc.file, vs.width, vs.height,
                                double(vs.fps_num) / vs.fps_den, seconds(p.duration), p.frames);
    o += "video time (s)       simulation time (s)   speed  what\n";
    if (p.title_card > 0)
        o += fmt::format("{:>8} - {:<8}   {:<21} {:<6} title card (fades out from {} s)\n", seconds(0), seconds(p.title_card), "(over the motion)",
                         "", seconds(p.title_card - p.title_fade));
    for (const auto& r : p.rows)
        o += fmt::format("{:>8} - {:<8}   {:>8} - {:<8}   {:<6} {}\n", seconds(r.video_from), seconds(r.video_to), seconds(r.sim_from),
                         seconds(r.sim_to), r.speed == 0 ? std::string("hold") : fmt::format("{:g}x", r.speed), r.what);
    for (const auto& t : p.texts)
        o += fmt::format("{:>8} - {:<8}   {:<21} {:<6} [[text]] {} (fades {:g} s in, {:g} s out): {}\n", seconds(t.at), seconds(t.until), "",
                         "", t.index, t.fade_in, t.fade_out, quote_input(t.markup, 48));
    const auto& e = p.estimate;
    // Tenths below 10 s (a short video's estimate is not "0 to 1 s"), whole seconds above.
    const auto secs = [](double x) { return x < 10 ? fmt::format("{:.1f}", x) : fmt::format("{:.0f}", x); };
    o += fmt::format("estimate: {} to {} s to render on a 2-core machine (docs/performance.md), peak memory about {:.0f} MB{}\n",
                     secs(e.seconds_low), secs(e.seconds_high), std::ceil(e.peak_mb),
                     e.measured_preset ? "" : fmt::format(" (measured with preset veryfast; '{}' was not measured)", vs.preset));
    return o;
}

}  // namespace kyvadlo::scene
