// The top-level tables' keys; the panel kinds declare theirs in panels/.
#include "scene/keys.hpp"

#include "sim/params.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene {

std::vector<std::string> key_names(const std::vector<key_decl>& keys) {
    std::vector<std::string> n;
    for (const auto& k : keys) n.push_back(k.name);
    return n;
}

const key_decl* find_key(const std::vector<key_decl>& keys, std::string_view name) {
    for (const auto& k : keys)
        if (k.name == name) return &k;
    return nullptr;
}

const key_decl& key_of(const table_decl& t, std::string_view name) {
    if (const auto* k = find_key(t.keys, name)) return *k;
    throw std::logic_error("[" + t.name + "] declares no key '" + std::string(name) + "'");
}

std::string short_number(double x) {
    // A power of ten far from 1 as 1e-3, 1e6; else fmt's shortest form without the exponent's
    // plus and leading zeros.
    if (x > 0 && (x < 0.01 || x >= 1e4)) {
        const double e = std::round(std::log10(x));
        if (std::pow(10.0, e) == x) return fmt::format("1e{}", static_cast<int>(e));
    }
    std::string s = fmt::format("{:g}", x);
    if (const auto e = s.find("e+"); e != std::string::npos) s.erase(e + 1, 1);
    for (const char* z : {"e0", "e-0"})
        if (const auto e = s.find(z); e != std::string::npos) s.erase(e + std::string(z).size() - 1, 1);
    return s;
}

std::string key_decl::value_decl::toml() const {
    if (kind == of::choice) return choice_def.empty() ? "" : fmt::format("\"{}\"", choice_def);
    if (!def) return "";
    if (kind == of::boolean) return *def != 0 ? "true" : "false";
    if (kind == of::integer) return fmt::format("{}", static_cast<long long>(*def));
    // Exactly the value (the shortest text that reads back as the same double), in SI.
    const std::string s = fmt::format("{}", *def);
    return s.find_first_of(".en") == std::string::npos ? s + ".0" : s;
}

namespace {
std::string with_unit(const std::string& number, kyvadlo::quantity q) {
    const auto u = bare_unit(q);
    return u.empty() ? number : number + " " + std::string(u);
}
std::string range_text(double lo, double hi, kyvadlo::quantity q) {
    return with_unit(short_number(lo) + " to " + short_number(hi), q);
}
}  // namespace

key_decl number_key(std::string name, std::string type, kyvadlo::quantity q, double def, double lo, double hi, std::string meaning) {
    key_decl k = number_key(std::move(name), std::move(type), q, with_unit(short_number(def), q), lo, hi, std::move(meaning));
    k.value->def = def;
    return k;
}

key_decl number_key(std::string name, std::string type, kyvadlo::quantity q, std::string def_text, double lo, double hi,
                    std::string meaning) {
    key_decl k{std::move(name), std::move(type), std::string(bare_unit(q)), std::move(def_text), range_text(lo, hi, q), std::move(meaning)};
    k.value = key_decl::value_decl{.kind = key_decl::value_decl::of::number, .q = q, .lo = lo, .hi = hi};
    return k;
}

key_decl integer_key(std::string name, long long def, long long lo, long long hi, std::string meaning) {
    key_decl k{std::move(name), "integer", "", fmt::format("{}", def), fmt::format("{} to {}", lo, hi), std::move(meaning)};
    k.value = key_decl::value_decl{.kind = key_decl::value_decl::of::integer, .lo = double(lo), .hi = double(hi), .def = double(def)};
    return k;
}

key_decl integer_key(std::string name, std::string def_text, long long lo, long long hi, std::string meaning) {
    key_decl k = integer_key(std::move(name), 0, lo, hi, std::move(meaning));
    k.def = std::move(def_text);
    k.value->def.reset();
    return k;
}

key_decl boolean_key(std::string name, bool def, std::string meaning) {
    key_decl k = computed_boolean_key(std::move(name), def ? "true" : "false", std::move(meaning));
    k.value->def = def ? 1 : 0;
    return k;
}

key_decl computed_boolean_key(std::string name, std::string def_text, std::string meaning) {
    key_decl k{std::move(name), "boolean", "", std::move(def_text), "", std::move(meaning)};
    k.value = key_decl::value_decl{.kind = key_decl::value_decl::of::boolean};
    return k;
}

key_decl choice_key(std::string name, std::string def, std::vector<std::string> choices, std::string meaning) {
    key_decl k{std::move(name), "string", "", fmt::format("\"{}\"", def), fmt::format("{}", fmt::join(choices, ", ")), std::move(meaning)};
    k.value = key_decl::value_decl{.kind = key_decl::value_decl::of::choice};
    k.value->choices = std::move(choices);
    k.value->choice_def = std::move(def);
    return k;
}

key_decl computed_choice_key(std::string name, std::string def_text, std::vector<std::string> choices, std::string meaning) {
    key_decl k = choice_key(std::move(name), "", std::move(choices), std::move(meaning));
    k.def = std::move(def_text);
    return k;
}

key_decl with_allowed(key_decl k, std::string allowed) {
    k.allowed = std::move(allowed);
    return k;
}

key_decl with_unit(key_decl k, std::string unit) {
    k.unit = std::move(unit);
    return k;
}

const table_decl& scene_table() {
    static const table_decl t{
        "scene", "The figure's title, output name, style, page size, resolution and formats.",
        {{"name", "string", "", "the file's stem", "a plain file name of 1 to 200 bytes: no / or \\, not starting with ., no control characters", "base name of the outputs"},
         {"title", "text", "", "\"\"", "", "the document's title (PDF metadata)"},
         {"style", "string", "", "\"thesis\"", "a style in styles/ (kyvadlo list), or a path ending in .toml in the scene file's folder or below (or below --data-root)",
          "the look; --style replaces it"},
         {"size", "[width, height] of page lengths", "pt", "[425.2, 255.1] pt (15 × 9 cm)", "each 36 pt to 14400 pt",
          "the page size of a figure (an animation's page is its video frame)"},
         number_key("dpi", "resolution", quantity::resolution, 300, 10, 2400, "the PNG's resolution; --dpi replaces it"),
         {"formats", "array of strings", "", "[\"svg\", \"pdf\", \"png\"]", "svg, pdf, png, ps, eps",
          "what render writes; --format replaces it"},
         with_allowed(boolean_key("panel_letters", false, "(a), (b), ... at each panel's top left, in reading order (by top, then left)"),
                      "figures only"),

         computed_choice_key("decimal", "the style's, else the language's (cs: comma, en: point)", {"comma", "point"},
                             "the decimal separator of the numbers the figure writes (ticks, labels, legends); files of data keep the point"),

         boolean_key("show_title", false, "draws the title above the panels (off: a thesis captions its figures itself)")}};
    return t;
}

const table_decl& video_table() {
    static const table_decl t{
        "video", "Makes the scene an animation: frame size, rate, duration and encoding.",
        {{"size", "[width, height] of integers", "pixels", "[1280, 720]", "even, 16 to 7680 × 4320", "the frame size"},
         {"fps", "integer, or [numerator, denominator]", "frames/s", "30", "1 to 240 frames/s; numerator and denominator 1 to 1000000, e.g. [30000, 1001] for 29.97",
          "the frame rate, kept exact"},
         with_allowed(number_key("duration", "time", quantity::time, 5, 0.01, 1e9, "the video's length; frames = duration × fps, rounded"),
                      "at least one frame; at most --max-frames frames"),
         integer_key("crf", 20, 0, 51, "the encoder's constant rate factor: lower is better and larger"),
         choice_key("preset", "veryfast", {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow"},
                    "the encoder's speed against size"),
         choice_key("format", "mp4", {"mp4", "webm", "gif", "webp", "png"},
                    "H.264 in MP4, VP9 in WebM, a GIF (one dithered palette), an animated WebP, or a numbered PNG sequence; --format replaces it"),
         choice_key("webp", "lossless", {"lossless", "lossy"},
                    "an animated WebP's compression: lossless (the drawn pixels exactly) or lossy (quality 90; 75 with --quality draft)"),
         with_allowed(number_key("speed", "number", quantity::plain, 1, 0, 1000,
                                 "simulation seconds per video second (0.25: four times slower), after the last segment"),
                      "more than 0, at most 1000"),
         {"segment", "array of tables", "", "none", "in order; each starts before the video ends",
          "parts of the video at their own speed, or stills",
          {{"until", "time", "s", "required unless hold", "after the previous segment's end", "the simulation time at which the segment ends"},
           {"speed", "number", "", "[video] speed", "more than 0, at most 1000", "simulation seconds per video second in the segment"},
           {"hold", "time", "s", "none", "more than 0; not with until or speed", "a still of this many video seconds at the simulation time reached"}}},
         {"overlay", "array of strings", "", "[\"time\", \"parameters\", \"energy\"]", "any of time, speed, parameters, energy; [] for none",
          "what the frames show over the picture: the time across the top, the speed (×0.25) beside it, and on pendulum panels the "
          "model's parameters and the energy (with the model it belongs to)"},
         with_allowed(boolean_key("show_speed", false, "the speed beside the time: overlay's \"speed\" for scenes without overlay"), "not with overlay"),
         {"title_card", "time", "s", "none", "more than 0, at most the duration; needs [scene] title",
          "the title shown large over the first seconds, fading into the scene"},
         {"subtitle", "text", "", "\"\"", "Pango markup; needs title_card", "a line under the title card's title"}}};
    return t;
}

const table_decl& model_table() {
    // The defaults are sim::model's own.
    const sim::model d{};
    const auto only_with = [](key_decl k, const char* kinds) { return with_allowed(k, k.allowed + "; only with " + kinds); };
    static const table_decl t{
        "model", "The pendulum: the equations and their parameters (default: the simple pendulum, l = 1 m, g = 9.8 m/s²).",
        {choice_key("kind", std::string(sim::to_string(d.kind)), {"linear", "linear-damped", "simple", "damped", "double", "driven", "linear-driven"},
                    "the equations"),
         number_key("l", "length", quantity::length, d.l, 1e-6, 1e6, "the single pendulum's length"),
         number_key("g", "acceleration", quantity::acceleration, d.g, 1e-6, 1e6, "gravity"),
         only_with(number_key("c", "rate", quantity::rate, d.c, 0, 1e6, "damping: φ̈ + cφ̇ + ..."),
                   "linear-damped, damped, driven or linear-driven"),
         number_key("m1", "mass", quantity::mass, d.m1, 1e-9, 1e9, "the double pendulum's upper bob"),
         number_key("m2", "mass", quantity::mass, d.m2, 1e-9, 1e9, "the double pendulum's lower bob"),
         number_key("l1", "length", quantity::length, d.l1, 1e-6, 1e6, "the double pendulum's upper arm"),
         number_key("l2", "length", quantity::length, d.l2, 1e-6, 1e6, "the double pendulum's lower arm"),
         // A bare number in 1/s² (an angular acceleration): no unit is read for it.
         with_unit(with_allowed(number_key("drive", "number", quantity::plain, d.drive, 0, 1e6,
                                           "the drive's amplitude A: φ̈ + cφ̇ + (g/l) sin φ = A cos(Ωt + ψ) (linear-driven: (g/l) φ)"),
                                "0 to 1e6 1/s²; only with driven or linear-driven"),
                   "1/s²"),
         only_with(number_key("omega_drive", "angular velocity", quantity::angular_velocity, d.omega_drive, 1e-6, 1e6,
                              "the drive's angular frequency Ω"),
                   "driven or linear-driven"),
         only_with(number_key("drive_phase", "angle", quantity::angle, d.drive_phase, -1e6, 1e6, "the drive's phase ψ at t = 0"),
                   "driven or linear-driven"),
         {"drive_steps", "array of [n, A]", "drive periods, 1/s²", "none",
          "n whole, ascending, from 1; A 0 to 1e6 1/s²; only with driven or linear-driven, in an animation",
          "the drive's amplitude turned in steps: from drive period n (t = 2πn/Ω) on it is A (before the first step: drive), the "
          "motion carrying its state across each step"}}};
    return t;
}

const table_decl& style_table() {
    // The defaults are the named style's (styles/*.toml, over render::style's own).
    const auto width = [](std::string name, double lo, double hi, std::string meaning) {
        return number_key(std::move(name), "page length", quantity::page_length, "the style's", lo, hi, std::move(meaning));
    };
    const auto fraction = [](std::string name, std::string meaning) {
        return number_key(std::move(name), "number", quantity::plain, "the style's", 0.005, 0.2, std::move(meaning));
    };
    const auto colour = [](std::string name, std::string meaning) {
        return key_decl{std::move(name), "colour", "", "the style's", "\"#rrggbb\" or \"#rrggbbaa\"", std::move(meaning)};
    };
    static const table_decl t{
        "style", "Fields that override the scene's named style (styles/*.toml hold the same keys).",
        {{"name", "string", "", "the style's", "", "the style's name"},
         {"font_family", "string", "", "the style's", "a Pango font family with Greek", "the text's font"},
         width("font_size", 2, 200, "axis labels and legends"),
         width("tick_font_size", 2, 200, "tick labels"),
         width("title_font_size", 2, 200, "panel titles"),
         fraction("video_text_height",
                  "animations: the smallest text's font size as a fraction of the frame's height (all text scaled up together to reach it)"),
         fraction("overlay_text_height",
                  "animations: the height of the overlays' digits (the time, the speed, the parameters and the energy) as a fraction of the "
                  "frame's height; 0.025 is 27 px at 1080p, 13.5 px seen at half size"),
         colour("background", "the page"),
         colour("foreground", "axes and text"),
         colour("grid_color", "grid lines"),
         {"palette", "array of colours", "", "the style's", "not empty", "the series' colours, in order, cycled"},
         {"dashes", "array of dash arrays", "pt", "the style's", "dash lengths > 0 pt; [] for solid",
          "the series' dash patterns, cycled with the palette"},
         colour("highlight", "highlighted curves (the separatrix)"),
         computed_choice_key("colormap", "the style's", {"viridis", "cividis", "grey"}, "heat maps, colour bars and surfaces"),
         width("line_width", 0.05, 50, "curves"),
         width("highlight_width", 0.05, 50, "highlighted curves"),
         width("axis_width", 0.05, 50, "axes"),
         width("grid_width", 0.05, 50, "grid lines"),
         width("tick_length", 0, 50, "major ticks (drawn inward)"),
         width("arrow_size", 0.5, 100, "arrow heads along curves"),
         computed_boolean_key("grid", "the style's", "grid lines at the major ticks"),
         computed_choice_key("decimal", "the scene's language (cs: comma, en: point)", {"comma", "point"},
                             "the decimal separator of the numbers a figure writes; [scene] decimal overrides it"),
         integer_key("tick_decimals", "as few as each label needs (10, 12,5, 15)", 0, 12,
                     "the decimals of every number tick label (not degrees, π or decades)"),
         computed_choice_key("unit_brackets", "the style's (square in every style of styles/)", {"square", "round"},
                             "how every kind's default axis labels write a unit: square t [s], round t (s); a label the scene gives is kept as written"),
         width("margin", 0, 500, "space around the figure"),
         width("panel_gap", 0, 500, "space between panels")}};
    return t;
}

const table_decl& text_table() {
    static const table_decl t{
        "text", "Text placed on the page ([[text]], any number): a caption or a note; in animations for a time.",
        {{"text", "text", "", "required", "Pango markup", "what is written"},
         {"position", "[x, y] of numbers", "", "required", "each 0 to 1", "where, as fractions of the page from its top left corner"},
         choice_key("anchor", "center", {"top-left", "top", "top-right", "left", "center", "right", "bottom-left", "bottom", "bottom-right"},
                    "which point of the text lies at position"),
         number_key("size", "page length", quantity::page_length, "the style's font_size; in animations at least 1/30 of the frame's height",
                    2, 500, "the font size"),
         {"color", "string", "", "the style's foreground", "#rrggbb, #rrggbbaa or a colour name (as a curve's color)", "the text's colour"},
         {"box", "boolean or colour", "", "false", "true (the style's background at 80 %) or #rrggbbaa", "a translucent box behind the text"},
         {"at", "time", "s", "0 s", "animations; before the video's end", "video time at which the text appears"},
         {"until", "time", "s", "the video's end", "animations; after at, at most the duration", "video time at which it is gone"},
         {"fade", "time, or [in, out] of times", "s", "0 s", "animations; each at most half of until - at", "fading in and out"}}};
    return t;
}

const std::vector<key_decl>& top_level_keys() {
    static const std::vector<key_decl> keys{
        {"scene", "table", "", "", "", scene_table().summary},
        {"model", "table", "", "", "", model_table().summary},
        {"style", "table", "", "", "", style_table().summary},
        {"panel", "array of tables", "", "required", "one or more [[panel]]", "what is drawn, where"},
        {"video", "table", "", "", "", video_table().summary},
        {"text", "array of tables", "", "none", "", text_table().summary},
    };
    return keys;
}

}  // namespace kyvadlo::scene
