#include "scene/panels/panel_unit.hpp"

#include "core/quote.hpp"
#include "scene/data_file.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/curve_panel.hpp"
#include "scene/panels/curve_style.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {

// Points a data panel keeps, all its curves together (16 bytes each).
constexpr std::size_t max_panel_points = 8'000'000;
// Columns one curve's `where` may compare.
constexpr std::size_t max_filters = 16;

key_decl delimiter_key() {
    return choice_key("delimiter", ",", {",", ";", "tab"}, "what separates the file's cells (tab: a tab character)");
}
key_decl decimal_key() {
    return with_allowed(choice_key("decimal", ".", {".", ","}, "the decimal separator of the file's numbers"),
                        "., or , with delimiter = \";\" or \"tab\"");
}

key_decl data_curve_key() {
    std::vector<key_decl> own{{"file", "string", "", "required",
          fmt::format("a CSV file in the scene file's folder or below (or below --data-root); at most {} MiB and {} rows",
                      max_data_bytes >> 20, max_data_rows),
          "the data: a header row of column names, then rows of numbers, comma-separated"},
         {"x", "string", "", "required", "a column name of the file's header", "the column drawn along x"},
         {"y", "string", "", "required", "a column name of the file's header", "the column drawn along y"},
         {"where", "table of strings", "", "every row", fmt::format("1 to {} column = \"text\" pairs, columns of the header", max_filters),
          "only the rows whose cells in these columns are exactly these texts (spaces and one pair of quotes around a cell "
          "removed, case kept); other rows' x and y cells may hold anything"}};
    own.push_back(delimiter_key());
    own.push_back(decimal_key());
    for (auto& k : point_mark_keys()) own.push_back(std::move(k));
    return curve_key(std::move(own), "the curves, each two columns of a file");
}

// The file's format: a spreadsheet in Czech writes 1,5;2,25.
csv_format read_format(const table_reader& t) {
    csv_format f;
    const std::string d = t.choice(delimiter_key()), dec = t.choice(decimal_key());
    f.delimiter = d == "tab" ? '\t' : d.front();
    f.decimal = dec.front();
    if (f.decimal == ',' && f.delimiter == ',')
        t.fail("decimal", "a decimal comma needs cells separated otherwise; give delimiter = \";\" (or \"tab\") too");
    return f;
}

// `where = { column = "text", ... }`: the column names are the file's, so they are not keys of
// a declared table, and each value must be text (a number's spelling in a file varies).
std::vector<row_filter> read_where(const table_reader& t) {
    const auto* n = t.node("where");
    if (!n) return {};
    const auto* tab = n->as_table();
    if (!tab) t.fail("where", "expected a table of column = \"text\", e.g. where = { method = \"dopri5\" }");
    if (tab->empty()) t.fail("where", "an empty table; give at least one column = \"text\"");
    if (tab->size() > max_filters) t.fail("where", fmt::format("{} columns; at most {}", tab->size(), max_filters));
    std::vector<row_filter> out;
    for (const auto& [k, v] : *tab) {
        const auto* s = v.as_string();
        if (!s)
            t.fail_at(v, "where", fmt::format("column '{}': expected the cells' text as a string (\"...\"); rows are kept by exact text",
                                              quote_input(k.str(), 40)));
        out.push_back({std::string(k.str()), s->get()});
    }
    return out;
}

// The node of the filter of column `column` in `where`, for an error's place.
const toml::node& where_entry(const table_reader& t, const std::string& column) {
    return *t.node("where")->as_table()->get(column);
}

// A column name as markup (names come from the file).
std::string escaped(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '&' ? "&amp;" : c == '<' ? "&lt;" : c == '>' ? "&gt;" : std::string(1, c);
    return out;
}

// kyvadlo simulate's columns are SI, so an axis of one takes its units ("120deg", "2s").
quantity quantity_of_column(const std::string& name) {
    if (name == "t") return quantity::time;
    if (name == "phi" || name == "gamma") return quantity::angle;
    if (name == "dphi" || name == "dgamma") return quantity::angular_velocity;
    return quantity::plain;
}

std::string required_string(const table_reader& t, const char* key) {
    if (!t.has(key)) t.fail(key, "required");
    const std::string v = t.string(key, "");
    if (v.empty()) t.fail(key, "must not be empty");
    return v;
}

void parse(const table_reader& r, panel_spec& p, curve_panel_options& own, const sim::model&) {
    std::vector<file_loc> locs;
    const auto tables = curve_tables(r, data_curve_key(), locs);
    std::vector<std::string> xs, ys;
    std::size_t points = 0;
    for (std::size_t i = 0; i < tables.size(); ++i) {
        const auto& t = tables[i];
        curve_spec c;
        c.loc = locs[i];
        const std::string file = required_string(t, "file");
        const std::vector<std::string> cols{required_string(t, "x"), required_string(t, "y")};
        const std::vector<row_filter> where = read_where(t);
        const csv_format format = read_format(t);
        csv_columns data;
        try {
            data = read_data_csv(r.file(), file, p.data_root, cols, where, format);
        } catch (const missing_column& e) {
            if (e.which() >= cols.size()) t.fail_at(where_entry(t, where[e.which() - cols.size()].column), "where", e.what());
            t.fail(e.which() == 0 ? "x" : "y", e.what());
        } catch (const no_rows_kept& e) {
            t.fail("where", e.what());
        } catch (const usage_error& e) {
            t.fail("file", e.what());
        }
        points += data.columns[0].size();
        if (points > max_panel_points)
            t.fail("file", fmt::format("the panel's curves would hold {} points; at most {} a panel", points, max_panel_points));
        c.points.reserve(data.columns[0].size());
        for (std::size_t k = 0; k < data.columns[0].size(); ++k) c.points.push_back({data.columns[0][k], data.columns[1][k]});
        read_curve_look(t, c, int(i));
        read_curve_marks(t, c);
        xs.push_back(cols[0]);
        ys.push_back(cols[1]);
        own.curves.push_back(std::move(c));
    }
    const auto same = [](const std::vector<std::string>& v) {
        return std::all_of(v.begin(), v.end(), [&](const std::string& s) { return s == v.front(); });
    };
    const auto axis = [&](const char* key, const std::vector<std::string>& cols) {
        const bool one = same(cols);
        // A fitted range replaces [1, 10], which a log axis allows too.
        return read_axis(r, key, one ? quantity_of_column(cols.front()) : quantity::plain,
                         {1.0, 10.0, render::axis_scale::linear, render::tick_kind::automatic, one ? escaped(cols.front()) : ""});
    };
    own.x_auto = !axis_has_range(r, "x");
    own.y_auto = !axis_has_range(r, "y");
    p.x = axis("x", xs);
    p.y = axis("y", ys);
}

void build(const scene&, const panel_spec&, const curve_panel_options& own, render::panel& out, render::figure& fig) {
    std::vector<render::polyline> samples;
    for (const auto& c : own.curves) samples.push_back(c.points);
    add_curve_layers(own, std::move(samples), out, fig);
}

}  // namespace

const panel_unit& data_unit() {
    static const panel_unit u = make_unit(kind<curve_panel_options>{
        .axes = true,
        .decl = {"data", "Columns of CSV files drawn against each other, such as a trajectory written by kyvadlo simulate.",
         {axis_key("x", "x column", "SI; t, phi, dphi, gamma, dgamma take their units",
                   "range fitted to the data, label the column's name"),
          axis_key("y", "y column", "SI; t, phi, dphi, gamma, dgamma take their units",
                   "range fitted to the data, label the column's name"),
          data_curve_key()},
         "[[panel]]\nkind = \"data\"\nx = { range = [0, 2.8], label = \"<i>t</i> [s]\" }\ny = { label = \"<i>φ</i> [rad]\" }\n"
         "legend = \"top-right\"\n\n[[panel.curve]]\nfile = \"data/simple-120deg.csv\"\nx = \"t\"\ny = \"phi\"\nlabel = \"simulate\"\n",
         "../tests/references/data-phase-plane.png"},
        .parse = parse, .build = build});
    return u;
}

}  // namespace kyvadlo::scene::panels
