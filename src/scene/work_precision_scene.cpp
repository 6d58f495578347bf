#include "scene/work_precision_scene.hpp"

#include "core/atomic_file.hpp"
#include "scene/unit_label.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

namespace fs = std::filesystem;

// Twelve colours, so that up to twelve series (eight methods of kyvadlo's, three of scipy's)
// differ in colour as well as in dash and marker (a style's palette has fewer).
constexpr const char* colours[] = {"#000000", "#0045ad", "#bf1a1a", "#008033", "#8c4d00", "#731a8c",
                                   "#008c99", "#e68000", "#cc3399", "#738000", "#737373", "#4da6f2"};
constexpr const char* markers[] = {"circle", "square", "triangle", "diamond"};
constexpr int columns = 3;

// A name as the data file's reader gives it back (spaces and one pair of quotes around it
// removed), so that a `where` of it finds its rows.
std::string as_cell(std::string s) {
    const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
    s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return s;
}

// A TOML basic string's contents.
std::string toml_escaped(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (static_cast<unsigned char>(c) < 0x20) out += fmt::format("\\u{:04x}", int(c));
        else out += c;
    }
    return out;
}

// Text as Pango markup (names come from peers' files).
std::string markup_escaped(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
    return out;
}

// The style's dash of series `s`, as the scene writes it.
std::string dash_of(const render::style& st, std::size_t s) {
    const std::vector<double> dash = render::series_dash(st, int(s));
    if (dash.empty()) return "\"solid\"";
    std::string d;
    for (double v : dash) d += fmt::format("{}{:g}", d.empty() ? "" : ", ", v);
    return "[" + d + "]";
}

// A panel's place in the grid of `rows` rows, as exact as a double prints.
std::string cell_position(std::size_t i, int rows) {
    return fmt::format("[{}, {}, {}, {}]", double(i % columns) / columns, double(i / columns) / rows, 1.0 / columns, 1.0 / rows);
}

}  // namespace

fs::path write_work_precision_scene(const std::vector<wp_case>& cases, const std::vector<wp_point>& points,
                                    const std::string& style, const render::style& st, const fs::path& out) {
    // Diverged points (rk4 past its stability limit) and angle errors beyond a turn say
    // nothing on a log scale: they stay in the tables, not in the diagram.
    const auto shown = [](const wp_point& r) { return std::isfinite(r.error) && r.error > 0 && r.error < 10 && r.ms > 0; };
    struct series {
        std::string tool, method;
    };
    std::vector<series> all;  // in order of appearance, which sets each one's look
    for (const auto& r : points) {
        const series s{as_cell(r.tool), as_cell(r.method)};
        if (s.method != "auto" && std::none_of(all.begin(), all.end(), [&](const series& t) { return t.tool == s.tool && t.method == s.method; }))
            all.push_back(s);
    }
    const int rows = int((cases.size() + columns) / columns);  // the legend takes the cell after the cases
    // A case's cell is 200 x 170 pt for 10 pt text; a style of larger text gets a larger page,
    // so that its ticks and labels keep their room.
    const double grow = std::max(1.0, st.font_size_pt / 10);
    const double marker_size = std::round(3.5 * grow * 10) / 10;  // pt
    std::string csv = "tool,case,method,error,ms\n";
    std::string toml = fmt::format(
        "# The work-precision diagram of kyvadlo bench accuracy: one panel a case, one curve a tool's method, from\n"
        "# work-precision.csv beside this file. Render it again, restyled or edited, with\n"
        "#   kyvadlo render work-precision.toml [--style NAME]\n"
        "[scene]\nname = \"work-precision\"\ntitle = \"kyvadlo work-precision\"\nstyle = \"{}\"\nsize = [{:g}, {:g}]\ndpi = 150\n"
        "formats = [\"svg\", \"png\"]\n",
        toml_escaped(style), std::round(columns * 200 * grow), std::round(rows * 170 * grow));
    for (const auto& c : cases) {
        const std::string name = as_cell(c.name);
        double emin = 1e300, emax = 0;
        for (const auto& r : points)
            if (as_cell(r.case_name) == name && shown(r)) emin = std::min(emin, r.error), emax = std::max(emax, r.error);
        if (emax == 0) continue;  // nothing to show: no panel
        const double e0 = std::pow(10.0, std::floor(std::log10(std::max(emin, 1e-17))));
        std::string curves;
        for (std::size_t s = 0; s < all.size(); ++s) {
            std::vector<std::pair<double, double>> pts;
            for (const auto& r : points)
                if (as_cell(r.case_name) == name && as_cell(r.tool) == all[s].tool && as_cell(r.method) == all[s].method && shown(r))
                    pts.emplace_back(std::max(r.error, e0), r.ms);
            if (pts.empty()) continue;
            std::sort(pts.begin(), pts.end());
            for (const auto& [e, ms] : pts) csv += fmt::format("{},{},{},{:.17g},{:.17g}\n", all[s].tool, name, all[s].method, e, ms);
            curves += fmt::format(
                "\n[[panel.curve]]\nfile = \"work-precision.csv\"\nwhere = {{ case = \"{}\", tool = \"{}\", method = \"{}\" }}\n"
                "x = \"error\"\ny = \"ms\"\ncolor = \"{}\"\ndash = {}\nmarker = \"{}\"\nmarker_size = {:g}\n",
                toml_escaped(name), toml_escaped(all[s].tool), toml_escaped(all[s].method), colours[s % std::size(colours)], dash_of(st, s),
                markers[s % std::size(markers)], marker_size);
        }
        toml += fmt::format("\n[[panel]]\nkind = \"data\"\nposition = {}\ntitle = \"{}\"\nx = {{ scale = \"log\", label = \"{}\" }}\n"
                            "y = {{ scale = \"log\", label = \"{}\" }}\n{}",
                            cell_position(&c - cases.data(), rows), toml_escaped(markup_escaped(name)),
                            toml_escaped(unit_label(c.x_label, c.x_unit, st)), toml_escaped(unit_label("time", "ms", st)), curves);
    }
    toml += fmt::format("\n[[panel]]\nkind = \"legend\"\nposition = {}\n", cell_position(cases.size(), rows));
    for (std::size_t s = 0; s < all.size(); ++s)
        toml += fmt::format("\n[[panel.entry]]\nlabel = \"{}\"\ncolor = \"{}\"\ndash = {}\nmarker = \"{}\"\nmarker_size = {:g}\n",
                            toml_escaped(markup_escaped(all[s].tool + " " + all[s].method)), colours[s % std::size(colours)], dash_of(st, s),
                            markers[s % std::size(markers)], marker_size);
    write_file_atomic((out / "work-precision.csv").string(), csv);
    const fs::path scene = out / "work-precision.toml";
    write_file_atomic(scene.string(), toml);
    return scene;
}

}  // namespace kyvadlo::scene
