#include "scene/video_timing.hpp"

#include "render/text.hpp"

#include "scene/keys.hpp"
#include "scene/panels/common.hpp"

#include "core/quote.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

// A speed key: simulation seconds per video second.
double read_speed(const table_reader& r, double def) {
    const double s = r.quantity("speed", quantity::plain, def, -1e300, 1e300);
    if (!(s > 0) || s > 1000)
        r.fail("speed", fmt::format("{:g}: allowed: more than 0, at most 1000 simulation seconds per video second (0.25 is four times "
                                    "slower; for a still, a [[video.segment]] with hold)", s));
    return s;
}

}  // namespace

double video_seconds(const video_spec& vs) { return double(vs.frames) * vs.fps_den / vs.fps_num; }

void read_video_timing(const table_reader& v, scene& sc) {
    auto& vs = sc.video;
    const double duration = video_seconds(vs);
    // The declared default; the range is checked here, with a hint for stills.
    vs.clock.speed = read_speed(v, *key_of(video_table(), "speed").value->def);
    if (const auto* segs = v.node("segment")) {
        const auto* arr = segs->as_array();
        if (!arr || !arr->is_array_of_tables()) v.fail("segment", "expected [[video.segment]] tables");
        double reached = 0;  // simulation time at the end of the segments so far
        const auto keys = key_names(find_key(video_table().keys, "segment")->keys);
        std::size_t index = 0;
        for (const auto& e : *arr) {
            const table_reader r = v.element("segment", *e.as_table(), ++index, keys);
            time_segment seg;
            if (r.has("hold")) {
                if (r.has("until") || r.has("speed"))
                    r.fail(r.has("until") ? "until" : "speed", "a segment is either a run (until, speed) or a still (hold), not both");
                seg.hold = r.quantity("hold", quantity::time, 0, -1e300, 1e300);
                if (!(seg.hold > 0)) r.fail("hold", fmt::format("{:g} s: allowed: more than 0 s of video", seg.hold));
            } else {
                if (!r.has("until")) r.fail("until", "a segment needs until (the simulation time it ends at) or hold (a still)");
                seg.until = r.quantity("until", quantity::time, 0, -1e300, 1e300);
                if (!(seg.until > reached))
                    r.fail("until", fmt::format("{:g} s: segments run in order; allowed: after {:g} s, where the segments before end",
                                                seg.until, reached));
                seg.speed = read_speed(r, vs.clock.speed);
                reached = seg.until;
            }
            // A segment that would start after the last frame is never shown.
            const double starts = segment_start(vs.clock, vs.clock.segments.size());
            if (!(starts < duration))
                r.fail(seg.hold > 0 ? "hold" : "until",
                       fmt::format("this segment starts at {:.4g} s of video, after the video's end ({:.4g} s); allowed: segments "
                                   "that start before it (a longer duration, or fewer segments)", starts, duration));
            vs.clock.segments.push_back(seg);
        }
    }
    vs.show_speed = v.boolean(key_of(video_table(), "show_speed"));
    if (const auto* n = v.node("overlay")) {
        if (v.has("show_speed")) v.fail("show_speed", "give the speed in overlay (\"speed\"), not show_speed beside it");
        const auto* arr = n->as_array();
        if (!arr) v.fail("overlay", "expected an array of names: any of time, speed, parameters, energy ([] for none)");
        vs.show_time = vs.show_speed = vs.show_parameters = vs.show_energy = false;
        const std::vector<std::string> names{"time", "speed", "parameters", "energy"};
        bool* flags[] = {&vs.show_time, &vs.show_speed, &vs.show_parameters, &vs.show_energy};
        for (const auto& e : *arr) {
            const auto* name = e.as_string();
            const auto it = name ? std::find(names.begin(), names.end(), name->get()) : names.end();
            if (it == names.end()) {
                const auto hint = name ? did_you_mean(name->get(), names) : std::nullopt;
                v.fail_at(e, "overlay", fmt::format("{}allowed: time, speed, parameters, energy{}", name ? fmt::format("'{}': ", quote_input(name->get())) : "",
                                                    hint ? fmt::format(" (did you mean '{}'?)", *hint) : ""));
            }
            bool& flag = *flags[it - names.begin()];
            if (flag) v.fail_at(e, "overlay", fmt::format("'{}' is listed twice", *it));
            flag = true;
        }
    }
    vs.title_card = v.quantity("title_card", quantity::time, 0, -1e300, 1e300);
    if (v.has("title_card")) {
        if (!(vs.title_card > 0) || vs.title_card > duration + 1e-9)
            v.fail("title_card", fmt::format("{:g} s: allowed: more than 0 s, at most the video's {:.4g} s", vs.title_card, duration));
        if (sc.title.empty()) v.fail("title_card", "a title card shows the scene's title: give [scene] title");
        try {
            render::check_markup(sc.title);
        } catch (const usage_error& e) {
            v.fail("title_card", fmt::format("the title card shows [scene] title as markup: {}", e.what()));
        }
    }
    vs.subtitle = v.text("subtitle", "");
    if (v.has("subtitle")) {
        panels::check_markup_at(v, "subtitle", vs.subtitle);
        if (!v.has("title_card")) v.fail("subtitle", "a subtitle is shown on the title card: give title_card too");
    }
}

}  // namespace kyvadlo::scene
