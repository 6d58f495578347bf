// Scene files: [scene], [model], [style], [[panel]]; see scenes/thesis/*.toml.
#include "core/quote.hpp"
#include "render/text.hpp"
#include "scene/keys.hpp"
#include "scene/model_reader.hpp"
#include "scene/overrides.hpp"
#include "scene/page_text.hpp"
#include "scene/panel_warnings.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/panel_unit.hpp"
#include "scene/scene.hpp"
#include "scene/style_reader.hpp"
#include "scene/toml_reader.hpp"
#include "scene/unit_label.hpp"
#include "scene/video_timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene {

namespace {

std::vector<std::string> kind_names() {
    std::vector<std::string> n;
    for (const auto* u : panel_units()) n.push_back(u->decl.name);
    std::sort(n.begin(), n.end());
    return n;
}

panel_spec read_panel(const toml::table& t, const table_reader& top, int index, const parse_options& opt, const sim::model& m,
                      const render::style& st) {
    const std::string& file = top.file();
    const std::string& lang = opt.lang;
    const std::string context = fmt::format("[[panel]] {}", index);
    // The kind decides the other keys, so read it before checking them.
    const auto* kn = t.get("kind");
    if (!kn || !kn->is_string())
        throw usage_error(fmt::format("{}: {}: kind: missing or not a string; allowed: {}",
                                      (kn ? location_of(file, *kn) : location_of(file, t)).str(), context,
                                      fmt::join(kind_names(), ", ")));
    const std::string kind(kn->as_string()->get());
    const panel_unit* unit = find_panel_unit(kind);
    if (!unit) {
        const auto hint = did_you_mean(kind, kind_names());
        throw usage_error(fmt::format("{}: {}: kind: '{}' is not a panel kind{}; allowed: {}", location_of(file, *kn).str(),
                                      context, quote_input(kind), hint ? fmt::format(" (did you mean '{}'?)", *hint) : "",
                                      fmt::join(kind_names(), ", ")));
    }
    std::vector<std::string> keys = key_names(common_panel_keys());
    for (auto& k : key_names(unit->decl.keys)) keys.push_back(std::move(k));
    // A key of other kinds only ('trail' in a figure panel): say which kinds take it.
    for (auto&& [k, v] : t) {
        const std::string key(k.str());
        if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
        std::vector<std::string> takers;
        for (const auto* u : panel_units())
            if (find_key(u->decl.keys, key)) takers.push_back(u->decl.name);
        if (takers.empty()) break;  // the reader says it is unknown, with a suggestion
        const file_loc loc = location_of_key(file, k);
        throw usage_error(fmt::format("{}: {}: '{}' is not a key of a {} panel; {} panels take it ('kyvadlo explain {}' lists its keys)",
                                      loc.str(), context, key, kind, fmt::join(takers, ", "), kind));
    }
    table_reader r(t, file, context, keys, lang);
    r.share_text_tally(top);
    // The driven models' kinds take them alone; the kinds that show any single pendulum's motion
    // take them too; no other kind takes them.
    if (unit->driven && !m.is_driven()) r.fail("kind", fmt::format("a {} panel needs a driven model ([model] kind = \"driven\" or \"linear-driven\")", kind));
    if (!unit->driven && !unit->also_driven && m.is_driven()) {
        std::vector<std::string> takers;
        for (const auto* u : panel_units())
            if (u->driven || u->also_driven) takers.push_back(u->decl.name);
        r.fail("kind", fmt::format("a {} panel does not take a driven model ([model] kind = \"driven\" or \"linear-driven\"); panels that do: {}", kind,
                                   fmt::join(takers, ", ")));
    }

    panel_spec p;
    p.unit = unit;
    p.loc = location_of(file, t);
    p.data_root = opt.data_root;
    if (r.has("position")) {
        const auto pos = r.quantities("position", quantity::plain);
        if (pos.size() != 4 || pos[0] < 0 || pos[1] < 0 || pos[2] <= 0 || pos[3] <= 0 || pos[0] + pos[2] > 1.0001 || pos[1] + pos[3] > 1.0001)
            r.fail("position", "expected [left, top, width, height] as fractions of the figure, inside [0, 1]");
        p.position = {pos[0], pos[1], pos[2], pos[3]};
    }
    p.title = r.text("title", "");
    panels::check_markup_at(r, "title", p.title);
    // Kinds without axes keep the usual ones; kinds with axes read them over their own defaults.
    p.x = panels::default_x(m);
    p.y = panels::default_y(m);
    unit->parse(r, p, m);
    for (axis_spec* a : {&p.x, &p.y}) {
        a->label = unit_label(a->label, a->unit, st);
        a->unit.clear();
    }
    // The axes' keys are read here for every kind with axes, annotations in its axes' units.
    if (unit->axes) {
        p.legend = panels::read_legend(r);
        p.annotations = panels::read_annotations(r, p);
    }
    if (const auto* n = t.get("legend")) p.legend_loc = location_of(file, *n);
    warn_panel_table(t, file, context, find_key(unit->decl.keys, "legend") != nullptr, p);
    return p;
}

}  // namespace

namespace {
scene parse_scene_root(const toml::table& root, const std::string& path, const parse_options& opt);
}  // namespace

scene parse_scene_file(const std::string& path, const parse_options& opt) {
    if (opt.lang != "cs" && opt.lang != "en")
        throw value_error("--lang", opt.lang, "cs, en");
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw usage_error(fmt::format("{}: no such scene file{}", path, ec ? ": " + ec.message() : ""));
    auto root = parse_toml_file(path);
    apply_overrides(root, opt.sets);
    return parse_scene_root(root, path, opt);
}

scene parse_scene_text(std::string_view text, const std::string& path, const parse_options& opt) {
    if (opt.lang != "cs" && opt.lang != "en")
        throw value_error("--lang", opt.lang, "cs, en");
    auto root = parse_toml_text(text, path);
    apply_overrides(root, opt.sets);
    return parse_scene_root(root, path, opt);
}

namespace {

// The name becomes file names (NAME.png, NAME.frame-000000.diff.png): it must fit the file system,
// and it is printed, so no control character.
constexpr const char* plain_name_rule = "a plain file name of 1 to 200 bytes (no '/', no leading '.', no control characters)";
bool plain_name(const std::string& n) {
    return !(n.empty() || n.size() > 200 || n.find_first_of("/\\") != std::string::npos || n.starts_with(".") ||
             std::any_of(n.begin(), n.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }));
}

scene parse_scene_root(const toml::table& root, const std::string& path, const parse_options& opt) {
    const table_reader top(root, path, std::string(top_level_context), key_names(top_level_keys()), opt.lang);
    scene sc;
    sc.file = path;
    sc.lang = opt.lang;
    sc.name = std::filesystem::path(path).stem().string();

    std::string style_name = "thesis";
    file_loc style_loc = top.where("scene");
    file_loc letters_loc;
    if (auto s = top.table("scene", key_names(scene_table().keys))) {
        sc.name = s->string("name", sc.name);
        if (!plain_name(sc.name)) s->fail("name", plain_name_rule);
        sc.title = s->text("title", "");
        sc.panel_letters = s->boolean(key_of(scene_table(), "panel_letters"));
        if (sc.panel_letters) letters_loc = s->where("panel_letters");
        sc.show_title = s->boolean(key_of(scene_table(), "show_title"));
        if (sc.show_title && sc.title.empty()) s->fail("show_title", "there is no title to show: give title");
        if (sc.show_title) panels::check_markup_at(*s, "title", sc.title);
        style_name = s->string("style", style_name);
        if (s->has("style")) style_loc = s->where("style");
        if (s->has("size")) {
            const auto size = s->quantities("size", quantity::page_length);
            if (size.size() != 2 || !(size[0] >= 36 && size[1] >= 36 && size[0] <= 14400 && size[1] <= 14400))
                s->fail("size", "expected [width, height], each from 36pt (1.27cm) to 14400pt (5.08m), e.g. [\"15cm\", \"9cm\"]; a bare number is pt");
            sc.width_pt = size[0];
            sc.height_pt = size[1];
        }
        sc.dpi = s->quantity(key_of(scene_table(), "dpi"));
        if (s->has("formats")) {
            sc.formats.clear();
            const auto* arr = s->node("formats")->as_array();
            if (!arr || arr->empty()) s->fail("formats", fmt::format("expected a non-empty array of: {}", render::format_names));
            for (const auto& e : *arr) {
                const auto f = e.is_string() ? render::parse_format(e.as_string()->get()) : std::nullopt;
                if (!f) s->fail_at(e, "formats", fmt::format("allowed: {}", render::format_names));
                sc.formats.push_back(*f);
            }
        }
    }
    if (auto v = top.table("video", key_names(video_table().keys))) {
        sc.animation = true;
        auto& vs = sc.video;
        if (v->has("size")) {
            const auto size = v->quantities("size", quantity::plain);
            if (size.size() != 2 || size[0] != std::floor(size[0]) || size[1] != std::floor(size[1]) || size[0] < 16 ||
                size[1] < 16 || size[0] > 7680 || size[1] > 4320 || int(size[0]) % 2 || int(size[1]) % 2)
                v->fail("size", "expected [width, height] in pixels, even, from 16 to 7680 x 4320");
            vs.width = int(size[0]);
            vs.height = int(size[1]);
        }
        if (const auto* f = v->node("fps")) {
            if (f->is_integer()) {
                vs.fps_num = int(v->integer("fps", 30, 1, 240));
            } else if (const auto* arr = f->as_array(); arr && arr->size() == 2 && (*arr)[0].is_integer() && (*arr)[1].is_integer()) {
                // Checked as 64-bit values: a cast first would wrap 4294967326 to 30.
                const std::int64_t num = (*arr)[0].value_or(std::int64_t{0}), den = (*arr)[1].value_or(std::int64_t{0});
                if (num < 1 || den < 1 || num > 1000000 || den > 1000000 || double(num) / double(den) > 240 || double(num) / double(den) < 1)
                    v->fail("fps", "a rate from 1 to 240 frames per second, numerator and denominator from 1 to 1000000");
                vs.fps_num = int(num);
                vs.fps_den = int(den);
            } else {
                v->fail("fps", "an integer, or [numerator, denominator] such as [30000, 1001]");
            }
        }
        const double duration = v->quantity(key_of(video_table(), "duration"));
        const double frames = std::round(duration * vs.fps_num / vs.fps_den);
        if (frames < 1) v->fail("duration", "at least one frame");
        if (frames > double(opt.limits.max_frames))
            v->fail("duration", fmt::format("{:.0f} frames at {:g} frames/s; at most {} ({})", frames, double(vs.fps_num) / vs.fps_den,
                                            opt.limits.max_frames,
                                            double(opt.limits.max_frames) < max_frames_ceiling ? "a shorter duration, or raise --max-frames"
                                                                                              : "a shorter duration or a lower fps: no more can be rendered"));
        vs.frames = static_cast<long long>(frames);
        vs.crf = int(v->integer(key_of(video_table(), "crf")));
        vs.preset = v->choice(key_of(video_table(), "preset"));
        vs.format = v->choice(key_of(video_table(), "format"));
        vs.webp = v->choice(key_of(video_table(), "webp"));
        read_video_timing(*v, sc);
        // A frame is drawn at 1 pt = 1 pixel.
        sc.width_pt = vs.width;
        sc.height_pt = vs.height;
        sc.dpi = 72;
    }
    // The file's stem, when no name is given, must be a name too: it is printed and names files.
    if (!plain_name(sc.name))
        throw usage_error(fmt::format("{}: the scene's output name '{}' (the file's stem) is not {}: give [scene] name", path,
                                      quote_input(sc.name), plain_name_rule));
    if (opt.dpi > 0 && !sc.animation) sc.dpi = opt.dpi;
    if (sc.width_pt * sc.dpi / 72 * sc.height_pt * sc.dpi / 72 > opt.limits.max_pixels)
        top.fail("scene", fmt::format("the PNG would have {:.3g} pixels; at most {:.3g} (lower dpi or size, or raise --max-pixels)",
                                      sc.width_pt * sc.dpi / 72 * sc.height_pt * sc.dpi / 72, opt.limits.max_pixels));
    try {
        if (!opt.style_override.empty()) {
            style_loc = file_loc{};  // "<command line>"
            sc.style = load_style(opt.style_override, opt.style_dirs);
        } else {
            sc.style = load_scene_style(style_name, path, opt.data_root, opt.style_dirs);
        }
    } catch (const usage_error& e) {
        throw usage_error(fmt::format("{}: {}", style_loc.str(), e.what()));
    }
    if (auto s = top.table("style", style_keys())) apply_style(*s, sc.style);
    // The decimal separator: [scene] decimal, else the style's, else the language's (Czech: 1,5).
    if (auto s = top.table("scene", key_names(scene_table().keys)); s && s->has("decimal"))
        sc.style.decimal = s->choice(key_of(scene_table(), "decimal")) == "comma" ? ',' : '.';
    else if (sc.style.decimal == 0)
        sc.style.decimal = sc.lang == "cs" ? ',' : '.';
    read_texts(top, sc);

    if (auto m = top.table("model", key_names(model_table().keys))) {
        sc.model = read_model(*m, sim::model{}, true);
        sc.drive_steps = read_drive_steps(*m, sc.model, sc.animation);
    }
    const auto* panels = top.node("panel");
    if (!panels) top.fail("panel", "a scene needs at least one [[panel]]");
    const auto* arr = panels->as_array();
    if (!arr || !arr->is_array_of_tables()) top.fail("panel", "expected [[panel]] tables");
    int index = 0;
    for (const auto& e : *arr) {
        sc.panels.push_back(read_panel(*e.as_table(), top, ++index, opt, sc.model, sc.style));
        const bool animated = sc.panels.back().unit->animated;
        if (animated != sc.animation)
            throw usage_error(fmt::format("{}: [[panel]] {}: kind: {}", sc.panels.back().loc.str(), index,
                                          animated ? "an animation panel needs a [video] table in the scene"
                                                   : "a figure panel cannot be part of an animation (a scene with [video])"));
    }
    if (sc.panel_letters && sc.animation)
        throw usage_error(fmt::format("{}: [scene]: panel_letters: label a figure's panels; an animation (a scene with [video]) has none",
                                      letters_loc.str()));
    check_scene_limits(sc, opt.limits);
    return sc;
}

}  // namespace

}  // namespace kyvadlo::scene
