#include "scene/panels/panel_unit.hpp"

#include "core/quote.hpp"
#include "core/units.hpp"
#include "scene/data_file.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/computed_curves.hpp"
#include "scene/panels/curve_panel.hpp"
#include "scene/panels/curve_style.hpp"

#include <algorithm>
#include <cmath>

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

key_decl unit_key(const char* axis) {
    return {fmt::format("{}_unit", axis), "string", "",
            "the header's 'name [unit]'; t, phi, dphi, gamma, dgamma: s, rad, rad/s; other columns none",
            physical_unit_names(),
            fmt::format("the unit of the {0} column's numbers (converted to SI); the {0} axis's range, ticks and annotations then "
                        "take units", axis)};
}

key_decl data_curve_key() {
    std::vector<key_decl> own{{"file", "string", "", "required (a file's curve)",
          fmt::format("a CSV file in the scene file's folder or below (or below --data-root); at most {} MiB and {} rows",
                      max_data_bytes >> 20, max_data_rows),
          "the data: a header row of column names, then rows of numbers, comma-separated"},
         {"x", "string", "", "required (a file's curve)", "a column name of the file's header", "the column drawn along x"},
         {"y", "string", "", "required (a file's curve)", "a column name of the file's header", "the column drawn along y"},
         {"where", "table of strings", "", "every row", fmt::format("1 to {} column = \"text\" pairs, columns of the header", max_filters),
          "only the rows whose cells in these columns are exactly these texts (spaces and one pair of quotes around a cell "
          "removed, case kept); other rows' x and y cells may hold anything"}};
    own.push_back(unit_key("x"));
    own.push_back(unit_key("y"));
    own.push_back(delimiter_key());
    own.push_back(decimal_key());
    for (auto& k : point_mark_keys()) own.push_back(std::move(k));
    // A computed curve beside the files' (lab points on the exact curve): time-series's keys.
    for (auto& k : computed_curve_keys()) {
        k.meaning = "a computed curve (against time, as in time-series): " + k.meaning;
        // Its default holds for a computed curve only: a file's curve refuses the key.
        k.value.reset();
        own.push_back(std::move(k));
    }
    return curve_key(std::move(own), "the curves: two columns of a file (file, x, y), or a quantity of a motion against time "
                                     "(quantity, start, model, method, tol, step, as in time-series)");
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

// A column's name and unit: `key`_unit where the curve gives it, else a header "name [unit]",
// else kyvadlo simulate's SI columns (t, phi, ...); a column of none is plain numbers.
struct column_unit {
    std::string name;          // without the header's unit
    quantity q = quantity::plain;
    double factor = 1;         // to SI
    bool degrees = false;      // written in degrees: the axis's ticks default to degrees
    bool computed = false;     // a computed curve's quantity: its name is markup
};

column_unit unit_of_column(const table_reader& t, const std::string& column, const char* key) {
    column_unit c{column};
    std::string unit;
    if (const auto open = column.rfind(" ["); open != std::string::npos && column.ends_with("]")) {
        const std::string inside = column.substr(open + 2, column.size() - open - 3);
        if (find_unit(inside)) {
            c.name = column.substr(0, open);
            unit = inside;
        }
    }
    if (unit.empty()) {
        if (column == "t") unit = "s";
        if (column == "phi" || column == "gamma") unit = "rad";
        if (column == "dphi" || column == "dgamma") unit = "rad/s";
    }
    const std::string ukey = fmt::format("{}_unit", key);
    if (t.has(ukey)) {
        unit = t.string(ukey, "");
        if (!find_unit(unit))
            t.fail(ukey, fmt::format("'{}' is not a unit; allowed: {}", quote_input(unit, 40), physical_unit_names()));
    }
    if (const auto u = find_unit(unit)) {
        c.q = u->q;
        c.factor = u->factor;
        c.degrees = unit == "deg" || unit == "°";
    }
    return c;
}

std::string required_string(const table_reader& t, const char* key) {
    if (!t.has(key)) t.fail(key, "required");
    const std::string v = t.string(key, "");
    if (v.empty()) t.fail(key, "must not be empty");
    return v;
}

// The keys only a file's curve takes.
const std::vector<std::string>& file_only_keys() {
    static const std::vector<std::string> k{"file", "x", "y", "where", "x_unit", "y_unit", "delimiter", "decimal", "marker", "marker_size", "line"};
    return k;
}

// A file's curve: its columns' rows (in SI) and units.
void parse_file_curve(const table_reader& r, const table_reader& t, const panel_spec& p, curve_spec& c, column_unit& ux, column_unit& uy,
                      std::size_t& points) {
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
    ux = unit_of_column(t, cols[0], "x");
    uy = unit_of_column(t, cols[1], "y");
    c.points.reserve(data.columns[0].size());
    for (std::size_t k = 0; k < data.columns[0].size(); ++k)
        c.points.push_back({data.columns[0][k] * ux.factor, data.columns[1][k] * uy.factor});
    read_curve_marks(t, c);
}

std::string unit_words(quantity q) { return q == quantity::plain ? "unitless" : "in " + std::string(bare_unit(q)); }

void parse(const table_reader& r, panel_spec& p, curve_panel_options& own, const sim::model& m) {
    std::vector<file_loc> locs;
    const auto tables = curve_tables(r, data_curve_key(), locs);
    // Each curve's x and y columns; a computed curve's are time and its quantity.
    std::vector<column_unit> xs, ys;
    std::size_t points = 0;
    for (std::size_t i = 0; i < tables.size(); ++i) {
        const auto& t = tables[i];
        curve_spec c;
        c.loc = locs[i];
        column_unit ux, uy;
        if (t.has("start") || t.has("quantity")) {
            for (const auto& k : file_only_keys())
                if (t.has(k))
                    t.fail(k, "a curve is either a file's columns (file, x, y, ...) or a quantity of a motion (quantity, start, model, "
                              "...), not both");
            parse_computed_curve(t, c, m, p.warnings);
            ux = {"t", quantity::time};
            const auto label = quantity_label(c.quantity, c.model.is_double());
            uy = {label.first, axis_quantity(c.quantity)};
            uy.computed = true;
        } else {
            for (const auto& k : computed_curve_keys())
                if (t.has(k.name))
                    t.fail(k.name, "a key of a computed curve, which needs start = [phi0, dphi0] (and no file); a file's curve "
                                   "draws its columns");
            parse_file_curve(r, t, p, c, ux, uy, points);
        }
        read_curve_look(t, c, int(i));
        xs.push_back(ux);
        ys.push_back(uy);
        own.curves.push_back(std::move(c));
    }
    const auto axis = [&](const char* key, const std::vector<column_unit>& cols) {
        const column_unit& first = cols.front();
        // Curves of one axis share its units, so that its range means one thing for all.
        for (std::size_t i = 1; i < cols.size(); ++i)
            if (cols[i].q != first.q)
                tables[i].fail(tables[i].has("start") ? "quantity" : cols[i].q == quantity::plain ? key : fmt::format("{}_unit", key),
                               fmt::format("the {} of this curve ('{}') is {} and curve 1's ('{}') {}: the curves of one axis share its "
                                           "unit (give {}_unit to a file's column)",
                                           key, quote_input(cols[i].name, 40), unit_words(cols[i].q), quote_input(first.name, 40),
                                           unit_words(first.q), key));
        const bool one = std::all_of(cols.begin(), cols.end(), [&](const column_unit& c) { return c.name == first.name; });
        // A computed quantity's name is markup already; a file's column is escaped.
        axis_spec def{1.0, 10.0, render::axis_scale::linear, first.degrees ? render::tick_kind::degrees : render::tick_kind::automatic,
                      one ? (first.computed ? first.name : escaped(first.name)) : "", std::string(bare_unit(first.q))};
        if (first.computed && one) def.unit = quantity_label(own.curves.front().quantity, own.curves.front().model.is_double()).second;
        // Degree ticks carry their unit.
        if (first.degrees) def.unit.clear();
        if (first.q == quantity::plain)
            def.unitless_note = fmt::format("the {0} column '{1}' has no unit; give it one with {0}_unit = \"s\" (or \"rad\", ...) on its "
                                            "[[panel.curve]], or a header '{1} [s]'",
                                            key, quote_input(first.name, 40));
        // A fitted range replaces [1, 10], which a log axis allows too.
        return read_axis(r, key, first.q, def);
    };
    own.x_auto = !axis_has_range(r, "x");
    own.y_auto = !axis_has_range(r, "y");
    p.x = axis("x", xs);
    p.y = axis("y", ys);
    // Computed curves run over the axis's range, or up to the files' last time.
    if (std::any_of(own.curves.begin(), own.curves.end(), [](const curve_spec& c) { return !c.quantity.empty(); })) {
        const auto first = std::find_if(own.curves.begin(), own.curves.end(), [](const curve_spec& c) { return !c.quantity.empty(); });
        const table_reader& t = tables[std::size_t(first - own.curves.begin())];
        own.t0 = own.x_auto ? 0 : p.x.min;
        own.t1 = own.x_auto ? 0 : p.x.max;
        for (const auto& c : own.curves)
            for (const auto& pt : c.points)
                if (own.x_auto && std::isfinite(pt.x)) own.t1 = std::max(own.t1, pt.x);
        if (own.x_auto && own.t1 == 0) own.t1 = 10;  // no file's time: as a time series
        if (!(own.t0 >= 0)) t.fail("start", "the motions start at t = 0: the x range starts at 0 s or later");
        if (own.t1 > 1e7) t.fail("start", fmt::format("the motion would run {:g} s; at most 1e7 s", own.t1));
    }
}

void build(const scene& sc, const panel_spec& p, const curve_panel_options& own, render::panel& out, render::figure& fig) {
    std::vector<render::polyline> samples;
    for (const auto& c : own.curves)
        samples.push_back(c.quantity.empty() ? c.points : compute_curve(sc, p, c, own.curves.size(), false, own.t0, own.t1).line);
    add_curve_layers(own, std::move(samples), out, fig);
}

double steps(const scene&, const panel_spec&, const curve_panel_options& own) {
    double total = 0;
    for (const auto& c : own.curves)
        if (!c.quantity.empty()) total += curve_steps(c, own.t1);
    return total;
}

}  // namespace

const panel_unit& data_unit() {
    static const panel_unit u = make_unit(kind<curve_panel_options>{
        .axes = true,
        .decl = {"data", "Columns of CSV files drawn against each other, such as a trajectory written by kyvadlo simulate.",
         {axis_key("x", "x column", "the column's, SI (x_unit); plain numbers for a column without a unit",
                   "range fitted to the data, label the column's name and unit"),
          axis_key("y", "y column", "the column's, SI (y_unit); plain numbers for a column without a unit",
                   "range fitted to the data, label the column's name and unit"),
          data_curve_key()},
         "[[panel]]\nkind = \"data\"\nx = { range = [0, 2.8], label = \"<i>t</i> [s]\" }\ny = { label = \"<i>φ</i> [rad]\" }\n"
         "legend = \"top-right\"\n\n[[panel.curve]]\nfile = \"data/simple-120deg.csv\"\nx = \"t\"\ny = \"phi\"\nlabel = \"simulate\"\n",
         "../tests/references/data-phase-plane.png"},
        .parse = parse, .build = build, .steps = steps});
    return u;
}

}  // namespace kyvadlo::scene::panels
