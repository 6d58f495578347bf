// The top-level tables' keys; the panel kinds declare theirs in panels/.
#include "scene/keys.hpp"

#include <cmath>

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
         {"dpi", "resolution", "dpi", "300", "10 to 2400", "the PNG's resolution; --dpi replaces it"},
         {"formats", "array of strings", "", "[\"svg\", \"pdf\", \"png\"]", "svg, pdf, png, ps, eps",
          "what render writes; --format replaces it"},
         {"panel_letters", "boolean", "", "false", "figures only",
          "(a), (b), ... at each panel's top left, in reading order (by top, then left)"},

         {"decimal", "string", "", "the style's, else the language's (cs: comma, en: point)", "comma, point",
          "the decimal separator of the numbers the figure writes (ticks, labels, legends); files of data keep the point"},

         {"show_title", "boolean", "", "false", "", "draws the title above the panels (off: a thesis captions its figures itself)"}}};
    return t;
}

const table_decl& video_table() {
    static const table_decl t{
        "video", "Makes the scene an animation: frame size, rate, duration and encoding.",
        {{"size", "[width, height] of integers", "pixels", "[1280, 720]", "even, 16 to 7680 × 4320", "the frame size"},
         {"fps", "integer, or [numerator, denominator]", "frames/s", "30", "1 to 240 frames/s; numerator and denominator 1 to 1000000, e.g. [30000, 1001] for 29.97",
          "the frame rate, kept exact"},
         {"duration", "time", "s", "5 s", "at least one frame; at most --max-frames frames",
          "the video's length; frames = duration × fps, rounded"},
         {"crf", "integer", "", "20", "0 to 51", "the encoder's constant rate factor: lower is better and larger"},
         {"preset", "string", "", "\"veryfast\"", "ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, veryslow",
          "the encoder's speed against size"},
         {"format", "string", "", "\"mp4\"", "mp4, webm, gif, webp, png",
          "H.264 in MP4, VP9 in WebM, a GIF (one dithered palette), an animated WebP, or a numbered PNG sequence; --format replaces it"},
         {"webp", "string", "", "\"lossless\"", "lossless, lossy",
          "an animated WebP's compression: lossless (the drawn pixels exactly) or lossy (quality 90; 75 with --quality draft)"},
         {"speed", "number", "", "1", "more than 0, at most 1000", "simulation seconds per video second (0.25: four times slower), after the last segment"},
         {"segment", "array of tables", "", "none", "in order; each starts before the video ends",
          "parts of the video at their own speed, or stills",
          {{"until", "time", "s", "required unless hold", "after the previous segment's end", "the simulation time at which the segment ends"},
           {"speed", "number", "", "[video] speed", "more than 0, at most 1000", "simulation seconds per video second in the segment"},
           {"hold", "time", "s", "none", "more than 0; not with until or speed", "a still of this many video seconds at the simulation time reached"}}},
         {"overlay", "array of strings", "", "[\"time\", \"parameters\", \"energy\"]", "any of time, speed, parameters, energy; [] for none",
          "what the frames show over the picture: the time across the top, the speed (×0.25) beside it, and on pendulum panels the "
          "model's parameters and the energy (with the model it belongs to)"},
         {"show_speed", "boolean", "", "false", "not with overlay", "the speed beside the time: overlay's \"speed\" for scenes without overlay"},
         {"title_card", "time", "s", "none", "more than 0, at most the duration; needs [scene] title",
          "the title shown large over the first seconds, fading into the scene"},
         {"subtitle", "text", "", "\"\"", "Pango markup; needs title_card", "a line under the title card's title"}}};
    return t;
}

const table_decl& model_table() {
    static const table_decl t{
        "model", "The pendulum: the equations and their parameters (default: the simple pendulum, l = 1 m, g = 9.8 m/s²).",
        {{"kind", "string", "", "\"simple\"", "linear, linear-damped, simple, damped, double, driven, linear-driven", "the equations"},
         {"l", "length", "m", "1 m", "1e-6 to 1e6 m", "the single pendulum's length"},
         {"g", "acceleration", "m/s²", "9.8 m/s²", "1e-6 to 1e6 m/s²", "gravity"},
         {"c", "rate", "1/s", "0", "0 to 1e6 1/s; only with linear-damped, damped, driven or linear-driven", "damping: φ̈ + cφ̇ + ..."},
         {"m1", "mass", "kg", "1 kg", "1e-9 to 1e9 kg", "the double pendulum's upper bob"},
         {"m2", "mass", "kg", "1 kg", "1e-9 to 1e9 kg", "the double pendulum's lower bob"},
         {"l1", "length", "m", "1 m", "1e-6 to 1e6 m", "the double pendulum's upper arm"},
         {"l2", "length", "m", "1 m", "1e-6 to 1e6 m", "the double pendulum's lower arm"},
         {"drive", "number", "1/s²", "0", "0 to 1e6 1/s²; only with driven or linear-driven", "the drive's amplitude A: φ̈ + cφ̇ + (g/l) sin φ = A cos(Ωt + ψ) (linear-driven: (g/l) φ)"},
         {"omega_drive", "angular velocity", "rad/s", "1 rad/s", "1e-6 to 1e6 rad/s; only with driven or linear-driven", "the drive's angular frequency Ω"},
         {"drive_phase", "angle", "rad", "0", "-1e6 to 1e6 rad; only with driven or linear-driven", "the drive's phase ψ at t = 0"}}};
    return t;
}

const table_decl& style_table() {
    const auto width = [](std::string name, std::string lo, std::string meaning) {
        return key_decl{std::move(name), "page length", "pt", "the style's", std::move(lo), std::move(meaning)};
    };
    const auto colour = [](std::string name, std::string meaning) {
        return key_decl{std::move(name), "colour", "", "the style's", "\"#rrggbb\" or \"#rrggbbaa\"", std::move(meaning)};
    };
    static const table_decl t{
        "style", "Fields that override the scene's named style (styles/*.toml hold the same keys).",
        {{"name", "string", "", "the style's", "", "the style's name"},
         {"font_family", "string", "", "the style's", "a Pango font family with Greek", "the text's font"},
         width("font_size", "2 to 200 pt", "axis labels and legends"),
         width("tick_font_size", "2 to 200 pt", "tick labels"),
         width("title_font_size", "2 to 200 pt", "panel titles"),
         {"video_text_height", "number", "", "0.025", "0.005 to 0.2",
          "animations: the smallest text's font size as a fraction of the frame's height (all text scaled up together to reach it)"},
         {"overlay_text_height", "number", "", "0.025", "0.005 to 0.2",
          "animations: the height of the overlays' digits (the time, the speed, the parameters and the energy) as a fraction of the "
          "frame's height; 0.025 is 27 px at 1080p, 13.5 px seen at half size"},
         colour("background", "the page"),
         colour("foreground", "axes and text"),
         colour("grid_color", "grid lines"),
         {"palette", "array of colours", "", "the style's", "not empty", "the series' colours, in order, cycled"},
         {"dashes", "array of dash arrays", "pt", "the style's", "dash lengths > 0 pt; [] for solid",
          "the series' dash patterns, cycled with the palette"},
         colour("highlight", "highlighted curves (the separatrix)"),
         {"colormap", "string", "", "the style's", "viridis, cividis, grey", "heat maps, colour bars and surfaces"},
         width("line_width", "0.05 to 50 pt", "curves"),
         width("highlight_width", "0.05 to 50 pt", "highlighted curves"),
         width("axis_width", "0.05 to 50 pt", "axes"),
         width("grid_width", "0.05 to 50 pt", "grid lines"),
         width("tick_length", "0 to 50 pt", "major ticks (drawn inward)"),
         width("arrow_size", "0.5 to 100 pt", "arrow heads along curves"),
         {"grid", "boolean", "", "the style's", "", "grid lines at the major ticks"},
         {"decimal", "string", "", "the scene's language (cs: comma, en: point)", "comma, point",
          "the decimal separator of the numbers a figure writes; [scene] decimal overrides it"},
         {"tick_decimals", "integer", "", "as few as each label needs (10, 12,5, 15)", "0 to 12",
          "the decimals of every number tick label (not degrees, π or decades)"},
         {"unit_brackets", "string", "", "square", "square, round",
          "how every kind's default axis labels write a unit: square t [s], round t (s); a label the scene gives is kept as written"},
         width("margin", "0 to 500 pt", "space around the figure"),
         width("panel_gap", "0 to 500 pt", "space between panels")}};
    return t;
}

const table_decl& text_table() {
    static const table_decl t{
        "text", "Text placed on the page ([[text]], any number): a caption or a note; in animations for a time.",
        {{"text", "text", "", "required", "Pango markup", "what is written"},
         {"position", "[x, y] of numbers", "", "required", "each 0 to 1", "where, as fractions of the page from its top left corner"},
         {"anchor", "string", "", "\"center\"", "top-left, top, top-right, left, center, right, bottom-left, bottom, bottom-right",
          "which point of the text lies at position"},
         {"size", "page length", "pt", "the style's font_size; in animations at least 1/30 of the frame's height", "2 to 500 pt", "the font size"},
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
