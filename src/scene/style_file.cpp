// Style files: styles/NAME.toml, every key a field of render::style.
#include "core/input_file.hpp"
#include "core/quote.hpp"
#include "scene/confined_file.hpp"
#include "scene/keys.hpp"
#include "scene/scene.hpp"
#include "scene/style_reader.hpp"
#include "scene/toml_reader.hpp"

#include <filesystem>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene {

const std::vector<std::string>& style_keys() {
    static const std::vector<std::string> keys = key_names(style_table().keys);
    return keys;
}

namespace {

render::color read_color(const table_reader& r, const toml::node& n, std::string_view key) {
    render::color c;
    if (!n.is_string() || !render::parse_color(n.as_string()->get(), c))
        r.fail_at(n, key, "expected a colour \"#rrggbb\" or \"#rrggbbaa\"");
    return c;
}

}  // namespace

void apply_style(const table_reader& r, render::style& st) {
    st.name = r.string("name", st.name);
    st.font_family = r.string("font_family", st.font_family);
    const auto pt = quantity::page_length;
    // Each number through its declaration ([style]); unset, the field keeps the style's value.
    const auto number = [&](const char* key, double& field) { field = r.quantity(key_of(style_table(), key), field); };
    number("font_size", st.font_size_pt);
    number("tick_font_size", st.tick_font_size_pt);
    number("title_font_size", st.title_font_size_pt);
    number("video_text_height", st.video_text_height);
    number("overlay_text_height", st.overlay_text_height);
    for (auto [key, field] : {std::pair{"background", &st.background}, std::pair{"foreground", &st.foreground},
                              std::pair{"grid_color", &st.grid_color}, std::pair{"highlight", &st.highlight}})
        if (const auto* n = r.node(key)) *field = read_color(r, *n, key);
    if (const auto* n = r.node("palette")) {
        const auto* arr = n->as_array();
        if (!arr || arr->empty()) r.fail("palette", "expected a non-empty array of colours");
        st.palette.clear();
        for (const auto& e : *arr) st.palette.push_back(read_color(r, e, "palette"));
    }
    if (const auto* n = r.node("dashes")) {
        const auto* arr = n->as_array();
        if (!arr || arr->empty()) r.fail("dashes", "expected a non-empty array of dash arrays (pt), [] for solid");
        st.dashes.clear();
        for (const auto& e : *arr) {
            const auto* d = e.as_array();
            if (!d) r.fail_at(e, "dashes", "expected an array of dash lengths in pt");
            std::vector<double> dash;
            for (const auto& x : *d) {
                const double v = r.quantity_of(x, "dashes", pt);
                if (!(v > 0)) r.fail_at(x, "dashes", "dash lengths must be > 0 pt");
                dash.push_back(v);
            }
            st.dashes.push_back(dash);
        }
    }
    if (r.has("colormap")) render::parse_colormap(r.choice(key_of(style_table(), "colormap")), st.map);
    if (r.has("unit_brackets"))
        st.brackets = r.choice(key_of(style_table(), "unit_brackets")) == "round" ? render::unit_brackets::round : render::unit_brackets::square;
    if (r.has("tick_decimals")) st.tick_decimals = int(r.integer(key_of(style_table(), "tick_decimals")));
    number("line_width", st.line_width_pt);
    number("highlight_width", st.highlight_width_pt);
    number("axis_width", st.axis_width_pt);
    number("grid_width", st.grid_width_pt);
    number("tick_length", st.tick_length_pt);
    number("arrow_size", st.arrow_size_pt);
    st.grid = r.boolean(key_of(style_table(), "grid"), st.grid);
    if (r.has("decimal")) st.decimal = r.choice(key_of(style_table(), "decimal")) == "comma" ? ',' : '.';
    number("margin", st.margin_pt);
    number("panel_gap", st.panel_gap_pt);
}

namespace {

// The style named `name` (no ".toml") in the installed style folders `dirs`.
std::string named_style_path(const std::string& name, const std::vector<std::string>& dirs) {
    // A name is looked up inside the style folders only; the file system's own errors (a
    // name too long, a folder that cannot be listed) become the caller's located error.
    if (name.empty() || name.size() > 200 || name.find_first_of("/\\") != std::string::npos || name.starts_with(".") ||
        name.find('\0') != std::string::npos)
        throw usage_error(fmt::format("style '{}' is not a style name: a plain name of 1 to 200 bytes (no '/', no leading '.'), "
                                      "or a path ending in .toml",
                                      quote_input(name, 60)));
    std::string path;
    std::vector<std::string> known;
    for (const auto& d : dirs) {
        std::error_code ec;
        const auto p = std::filesystem::path(d) / (name + ".toml");
        if (path.empty() && std::filesystem::exists(p, ec)) path = p.string();
        if (std::filesystem::is_directory(d, ec))
            for (const auto& e : std::filesystem::directory_iterator(d, ec))
                if (e.path().extension() == ".toml") known.push_back(quote_input(e.path().stem().string(), 60));
    }
    if (path.empty()) {
        std::sort(known.begin(), known.end());
        const auto hint = did_you_mean(name, known);
        throw usage_error(fmt::format("style '{}' not found{}; known styles: {}", quote_input(name, 60),
                                      hint ? fmt::format(" (did you mean '{}'?)", *hint) : "", fmt::join(known, ", ")));
    }
    return path;
}

render::style style_of(const toml::table& t, const std::string& path) {
    render::style st;
    st.name = std::filesystem::path(path).stem().string();
    apply_style(table_reader(t, path, "style", style_keys(), "cs"), st);
    return st;
}

}  // namespace

render::style load_style(const std::string& name_or_path, const std::vector<std::string>& dirs) {
    // A path is the user's own choice on the command line: read wherever it is.
    const std::string path = name_or_path.ends_with(".toml") ? name_or_path : named_style_path(name_or_path, dirs);
    return style_of(parse_toml_file(path), path);
}

render::style load_scene_style(const std::string& name_or_path, const std::string& scene_file, const std::string& data_root,
                               const std::vector<std::string>& dirs) {
    if (!name_or_path.ends_with(".toml")) {
        const std::string path = named_style_path(name_or_path, dirs);
        return style_of(parse_toml_file(path), path);
    }
    // A scene's style file is confined as its data files are: nothing outside is opened, so
    // no message can quote what such a file holds.
    const std::string shown = quote_input(name_or_path);
    const int fd = open_confined(scene_file, name_or_path, data_root, "style file");
    return style_of(parse_toml_text(read_input_fd(fd, shown, max_toml_bytes, "style file"), shown), shown);
}

}  // namespace kyvadlo::scene
