#include "scene/page_text.hpp"

#include "scene/keys.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/curve_style.hpp"
#include "scene/video_timing.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

struct anchor_name {
    std::string_view name;
    double x, y;
};
constexpr std::array<anchor_name, 9> anchors{{{"top-left", 0, 0}, {"top", 0.5, 0}, {"top-right", 1, 0},
                                              {"left", 0, 0.5}, {"center", 0.5, 0.5}, {"right", 1, 0.5},
                                              {"bottom-left", 0, 1}, {"bottom", 0.5, 1}, {"bottom-right", 1, 1}}};

// A time of video with a plain message when it is out of [lo, hi].
double video_time(const table_reader& r, std::string_view key, double def, double lo, double hi, const std::string& allowed) {
    const double t = r.quantity(key, quantity::time, def, -1e300, 1e300);
    if (!(t >= lo && t <= hi)) r.fail(key, fmt::format("{:g} s: allowed: {}", t, allowed));
    return t;
}

text_spec read_text(const table_reader& r, const scene& sc) {
    text_spec t;
    auto& item = t.item;
    if (!r.has("text")) r.fail("text", "a [[text]] needs text (Pango markup, or { cs = \"...\", en = \"...\" })");
    item.markup = r.text("text", "");
    panels::check_markup_at(r, "text", item.markup);
    if (!r.has("position")) r.fail("position", "a [[text]] needs position = [x, y], fractions of the page from its top left corner");
    const auto pos = r.quantities("position", quantity::plain);
    if (pos.size() != 2 || !(pos[0] >= 0 && pos[0] <= 1 && pos[1] >= 0 && pos[1] <= 1))
        r.fail("position", "the text must lie on the page: [x, y] with each from 0 to 1 (fractions of the page from its top left corner)");
    item.x = pos[0];
    item.y = pos[1];
    const std::string anchor = r.choice(key_of(text_table(), "anchor"));
    const auto* a = std::find_if(anchors.begin(), anchors.end(), [&](const anchor_name& n) { return n.name == anchor; });
    if (a == anchors.end()) throw std::logic_error("[[text]] anchor '" + anchor + "' is declared but has no place");
    item.anchor_x = a->x;
    item.anchor_y = a->y;
    // Readable by default: the style's body text, and in a video at least 1/30 of the frame's
    // height (24 px at 720p), which a viewer reads at a glance.
    const double readable = sc.animation ? std::max(sc.style.font_size_pt, sc.height_pt / 30) : sc.style.font_size_pt;
    item.size_pt = r.quantity(key_of(text_table(), "size"), readable);
    item.c = panels::read_color(r, "color");
    if (const auto* b = r.node("box")) {
        if (b->is_boolean()) {
            if (b->as_boolean()->get()) item.box = {sc.style.background.r, sc.style.background.g, sc.style.background.b, 0.8};
        } else {
            if (!b->is_string()) r.fail("box", "expected true, false or a colour such as \"#ffffffc0\"");
            item.box = *panels::read_color(r, "box");
        }
    }
    const bool timed = r.has("at") || r.has("until") || r.has("fade");
    if (timed && !sc.animation)
        r.fail(r.has("at") ? "at" : r.has("until") ? "until" : "fade", "at, until and fade are times in a video: only in an animation (a scene with [video])");
    if (!timed) return t;
    t.timed = true;
    const double end = video_seconds(sc.video);
    t.at = video_time(r, "at", 0, 0, end, fmt::format("0 s to before the video's end ({:.4g} s)", end));
    if (r.has("at") && !(t.at < end)) r.fail("at", fmt::format("{:g} s: allowed: before the video's end ({:.4g} s)", t.at, end));
    t.until = video_time(r, "until", end, 0, end, fmt::format("at most the video's end ({:.4g} s)", end));
    if (!(t.until > t.at)) r.fail("until", fmt::format("{:g} s: the text must disappear after it appears (at = {:g} s)", t.until, t.at));
    if (const auto* f = r.node("fade")) {
        if (f->is_array()) {
            const auto fades = r.quantities("fade", quantity::time);
            if (fades.size() != 2) r.fail("fade", "expected a time, or [in, out] of times");
            t.fade_in = fades[0];
            t.fade_out = fades[1];
        } else {
            t.fade_in = t.fade_out = r.quantity("fade", quantity::time, 0, -1e300, 1e300);
        }
        const double half = 0.5 * (t.until - t.at);
        if (!(t.fade_in >= 0 && t.fade_out >= 0 && t.fade_in <= half + 1e-9 && t.fade_out <= half + 1e-9))
            r.fail("fade", fmt::format("fades of {:g} s in and {:g} s out: allowed: 0 s to half the text's {:g} s (until - at)", t.fade_in,
                                       t.fade_out, t.until - t.at));
    }
    return t;
}

}  // namespace

void read_texts(const table_reader& top, scene& sc) {
    const auto* n = top.node("text");
    if (!n) return;
    const auto* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) top.fail("text", "expected [[text]] tables");
    std::size_t index = 0;
    for (const auto& e : *arr) {
        const table_reader r = top.element("text", *e.as_table(), ++index, key_names(text_table().keys));
        sc.texts.push_back(read_text(r, sc));
        sc.texts.back().loc = location_of(top.file(), e);
    }
}

double text_alpha(const text_spec& t, double v) {
    if (!t.timed) return 1;
    if (v < t.at || v >= t.until) return 0;
    double a = 1;
    if (t.fade_in > 0) a = std::min(a, (v - t.at) / t.fade_in);
    if (t.fade_out > 0) a = std::min(a, (t.until - v) / t.fade_out);
    return std::clamp(a, 0.0, 1.0);
}

void add_fixed_page(const scene& sc, render::figure& fig) {
    if (sc.show_title) fig.title = sc.title;
    // A frame is as many points as pixels: at least 1/24 of its height, to be read at a glance.
    if (sc.animation) fig.title_size_pt = std::max(1.25 * sc.style.title_font_size_pt, sc.height_pt / 24);
    for (const auto& t : sc.texts)
        if (!t.timed) fig.texts.push_back(t.item);
}

void add_timed_page(const scene& sc, double v, render::figure& fig) {
    for (const auto& t : sc.texts) {
        const double a = text_alpha(t, v);
        if (!t.timed || !(a > 0)) continue;
        fig.texts.push_back(t.item);
        fig.texts.back().alpha = a;
        fig.texts.back().moving = true;
    }
    const auto& vs = sc.video;
    if (vs.title_card > 0 && v < vs.title_card) {
        // Held, then fading into the scene over its last quarter (at most a second).
        const double fade = std::min(1.0, 0.25 * vs.title_card);
        render::page_cover card;
        card.fill = sc.style.background;
        card.alpha = std::clamp((vs.title_card - v) / fade, 0.0, 1.0);
        render::page_text title;
        title.markup = "<b>" + sc.title + "</b>";
        title.y = vs.subtitle.empty() ? 0.5 : 0.47;
        title.anchor_y = vs.subtitle.empty() ? 0.5 : 1;
        title.size_pt = std::max(1.5 * sc.style.font_size_pt, sc.height_pt / 12);
        card.texts.push_back(title);
        if (!vs.subtitle.empty()) {
            render::page_text sub;
            sub.markup = vs.subtitle;
            sub.y = 0.53;
            sub.anchor_y = 0;
            sub.size_pt = std::max(sc.style.font_size_pt, sc.height_pt / 24);
            card.texts.push_back(sub);
        }
        fig.cover = std::move(card);
    }
}

}  // namespace kyvadlo::scene
