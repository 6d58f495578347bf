#include "scene/data_file.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"
#include "core/quote.hpp"
#include "scene/confined_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string_view>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace fs = std::filesystem;

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

// A cell or a name without one pair of surrounding double quotes (quoted commas are not read).
std::string_view unquoted(std::string_view c) {
    if (c.size() >= 2 && c.front() == '"' && c.back() == '"') c = c.substr(1, c.size() - 2);
    return c;
}

// The cells of a line into `cells`, at most `most` + 1 of them: a row of a million commas is
// refused for having more than `most` without being split (or held) whole.
void split(std::string_view line, std::size_t most, char delimiter, std::vector<std::string_view>& cells) {
    cells.clear();
    for (std::size_t a = 0;;) {
        const std::size_t b = line.find(delimiter, a);
        cells.push_back(trim(line.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a)));
        if (b == std::string_view::npos || cells.size() > most) break;
        a = b + 1;
    }
}

// The number of cells in a line (its delimiters and one).
std::size_t cell_count(std::string_view line, char delimiter) { return std::size_t(std::count(line.begin(), line.end(), delimiter)) + 1; }

}  // namespace

csv_columns read_data_csv(const std::string& scene_file, const std::string& name, const std::string& data_root,
                          const std::vector<std::string>& wanted, const std::vector<row_filter>& where, csv_format format) {
    const std::string text = read_input_fd(open_confined(scene_file, name, data_root, "data file"), quote_input(name), max_data_bytes, "data file");

    csv_columns t;
    t.path = quote_input(name);
    std::vector<std::size_t> index, filter_index;  // of each wanted and each filter column in the rows
    // For the message when no row is kept: how many rows each filter keeps, and the column's first values.
    struct filter_seen {
        std::size_t matches = 0;
        std::vector<std::string> values;
    };
    std::vector<filter_seen> seen(where.size());
    std::size_t line_no = 0, pos = 0, rows = 0, kept = 0;
    std::string_view all(text);
    // A byte-order mark (spreadsheets write one) is not part of the first column's name.
    if (all.substr(0, 3) == "\xEF\xBB\xBF") all.remove_prefix(3);
    bool header = true;
    std::vector<std::string_view> cells;
    std::string number;  // a cell with its decimal comma made a point
    while (pos < all.size()) {
        std::size_t end = all.find('\n', pos);
        if (end == std::string_view::npos) end = all.size();
        const std::string_view line = all.substr(pos, end - pos);
        pos = end + 1;
        // A file of a million rows takes a while: a signal is honoured within a few thousand.
        if (++line_no % 4096 == 0) throw_if_interrupted();
        if (trim(line).empty()) {
            // Blank lines only at the end (a trailing newline or two); elsewhere a row is missing.
            if (all.find_first_not_of(" \t\r\n", pos) == std::string_view::npos) break;
            throw usage_error(fmt::format("{}:{}: an empty line among the rows", t.path, line_no));
        }
        split(line, header ? max_data_columns : t.names.size(), format.delimiter, cells);
        if (header) {
            if (cells.size() > max_data_columns)
                throw usage_error(fmt::format("{}:{}: {} columns; at most {}", t.path, line_no, cell_count(line, format.delimiter), max_data_columns));
            for (auto c : cells) t.names.emplace_back(unquoted(c));
            const auto column = [&](const std::string& col, std::size_t which) {
                std::size_t k = 0;
                while (k < t.names.size() && t.names[k] != col) ++k;
                if (k == t.names.size()) {
                    std::string list;
                    for (std::size_t j = 0; j < t.names.size() && j < 50; ++j) list += (j ? ", " : "") + quote_input(t.names[j], 40);
                    if (t.names.size() > 50) list += fmt::format(" and {} more", t.names.size() - 50);
                    // A spreadsheet's semicolon-separated file read as comma-separated is one column.
                    const std::string hint = format.delimiter != ';' && line.find(';') != std::string_view::npos
                                                 ? "; the header holds ';', so the file looks semicolon-separated: give delimiter = \";\" "
                                                   "(and decimal = \",\" for numbers written 1,5)"
                                                 : "";
                    throw missing_column(which, fmt::format("{}: no column '{}'; the header has: {}{}", t.path, quote_input(col, 40), list, hint));
                }
                return k;
            };
            for (std::size_t w = 0; w < wanted.size(); ++w) index.push_back(column(wanted[w], w));
            for (std::size_t f = 0; f < where.size(); ++f) filter_index.push_back(column(where[f].column, wanted.size() + f));
            t.columns.resize(wanted.size());
            header = false;
            continue;
        }
        if (cells.size() != t.names.size())
            throw usage_error(fmt::format("{}:{}: {} cells where the header has {} columns", t.path, line_no, cell_count(line, format.delimiter), t.names.size()));
        if (++rows > max_data_rows)
            throw usage_error(fmt::format("{}: more than {} rows; a data file may have at most {}", t.path, max_data_rows, max_data_rows));
        bool keep = true;
        for (std::size_t f = 0; f < where.size(); ++f) {
            const std::string_view cell = unquoted(cells[filter_index[f]]);
            if (cell == where[f].value) ++seen[f].matches;
            else keep = false;
            if (seen[f].values.size() < 12 && std::find(seen[f].values.begin(), seen[f].values.end(), cell) == seen[f].values.end())
                seen[f].values.emplace_back(cell);
        }
        if (!keep) continue;
        ++kept;
        for (std::size_t w = 0; w < wanted.size(); ++w) {
            // A quoted number is a number, as a quoted name is a name.
            const auto cell = unquoted(cells[index[w]]);
            // A decimal comma is read as the point it stands for; a point in such a file is no number.
            std::string_view c = cell;
            if (format.decimal != '.') {
                number.assign(cell);
                for (char& ch : number)
                    if (ch == '.') ch = 'x';
                    else if (ch == format.decimal) ch = '.';
                c = number;
            }
            double v = 0;
            const auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
            if (c.empty() || ec != std::errc{} || ptr != c.data() + c.size() || !std::isfinite(v))
                throw usage_error(fmt::format("{}:{}: column '{}': '{}' is not a finite number{}", t.path, line_no,
                                              quote_input(t.names[index[w]], 24), quote_input(cell, 24),
                                              format.decimal == '.' && cell.find(',') != std::string_view::npos
                                                  ? "; for numbers written with a decimal comma give decimal = \",\""
                                                  : ""));
            t.columns[w].push_back(v);
        }
    }
    if (header) throw usage_error(fmt::format("{}: the file is empty; expected a header row of column names and rows of numbers", t.path));
    if (rows == 0) throw usage_error(fmt::format("{}: only a header row; expected rows of numbers below it", t.path));
    if (kept == 0) {
        for (std::size_t f = 0; f < where.size(); ++f) {
            if (seen[f].matches > 0) continue;
            std::string list;
            for (std::size_t j = 0; j < seen[f].values.size(); ++j) list += fmt::format("{}\"{}\"", j ? ", " : "", quote_input(seen[f].values[j], 40));
            throw no_rows_kept(fmt::format("{}: no row has {} = \"{}\" (compared exactly); the column holds {}{}", t.path,
                                           quote_input(where[f].column, 40), quote_input(where[f].value, 40), list,
                                           seen[f].values.size() == 12 ? ", ..." : ""));
        }
        std::string both;
        for (std::size_t f = 0; f < where.size(); ++f) both += fmt::format("{}{} = \"{}\"", f ? " and " : "", quote_input(where[f].column, 40), quote_input(where[f].value, 40));
        throw no_rows_kept(fmt::format("{}: no row has {} together; each holds on some rows, never all on one", t.path, both));
    }
    return t;
}

}  // namespace kyvadlo::scene
