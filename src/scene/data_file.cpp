#include "scene/data_file.hpp"

#include "core/error.hpp"
#include "core/input_file.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <string_view>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace fs = std::filesystem;

std::string sanitized(const std::string& s, std::size_t max) {
    std::string out;
    for (std::size_t i = 0; i < s.size() && i < max; ++i) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        out += (c >= 0x20 && c < 0x7f) ? char(c) : '?';
    }
    if (s.size() > max) out += "...";
    return out;
}

namespace {

// The canonical `p` (links resolved), or a usage_error saying why not.
fs::path canonical_of(const fs::path& p, const std::string& shown, const char* what) {
    std::error_code ec;
    fs::path c = fs::canonical(p, ec);
    if (ec) throw usage_error(fmt::format("{}: cannot find the {}: {}", sanitized(shown, 200), what, ec.message()));
    return c;
}

// Opens `rel` (no links, no . or ..) below the folder `root` one component at a time, never
// following a link: one that appears after the canonical path was found is refused.
int open_below(const fs::path& root, const fs::path& rel, const std::string& shown) {
    int dir = ::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0) throw usage_error(fmt::format("{}: cannot open its folder: {}", sanitized(shown, 200), std::strerror(errno)));
    std::vector<std::string> parts;
    for (const auto& c : rel) parts.push_back(c.string());
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const bool last = i + 1 == parts.size();
        const int fd = ::openat(dir, parts[i].c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | (last ? O_NONBLOCK : O_DIRECTORY));
        const int e = errno;
        ::close(dir);
        if (fd < 0)
            throw usage_error(fmt::format("{}: cannot open the data file: {}", sanitized(shown, 200),
                                          e == ELOOP ? "a symbolic link appeared on its path" : std::strerror(e)));
        dir = fd;
    }
    return dir;
}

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
void split(std::string_view line, std::size_t most, std::vector<std::string_view>& cells) {
    cells.clear();
    for (std::size_t a = 0;;) {
        const std::size_t b = line.find(',', a);
        cells.push_back(trim(line.substr(a, b == std::string_view::npos ? std::string_view::npos : b - a)));
        if (b == std::string_view::npos || cells.size() > most) break;
        a = b + 1;
    }
}

// The number of cells in a line (its commas and one).
std::size_t cell_count(std::string_view line) { return std::size_t(std::count(line.begin(), line.end(), ',')) + 1; }

}  // namespace

csv_columns read_data_csv(const std::string& scene_file, const std::string& name, const std::string& data_root,
                          const std::vector<std::string>& wanted, const std::vector<row_filter>& where) {
    const fs::path given(name);
    if (name.empty()) throw usage_error("an empty file name");
    if (name.find('\0') != std::string::npos) throw usage_error("a file name with a NUL byte");
    if (data_root.empty()) {
        if (given.is_absolute())
            throw usage_error(fmt::format("'{}' is an absolute path; a data file must lie in the scene file's folder or below "
                                          "(or allow another folder with --data-root)",
                                          sanitized(name, 200)));
        for (const auto& c : given)
            if (c == "..")
                throw usage_error(fmt::format("'{}' has a '..' component; a data file must lie in the scene file's folder or below "
                                              "(or allow another folder with --data-root)",
                                              sanitized(name, 200)));
    }
    const fs::path scene_dir = fs::absolute(fs::path(scene_file)).parent_path();
    const fs::path root = canonical_of(data_root.empty() ? scene_dir : fs::path(data_root), data_root.empty() ? scene_dir.string() : data_root,
                                       data_root.empty() ? "scene file's folder" : "--data-root folder");
    const fs::path file = canonical_of(given.is_absolute() ? given : scene_dir / given, name, "data file");
    const fs::path rel = file.lexically_relative(root);
    if (rel.empty() || *rel.begin() == ".." || rel == ".")
        throw usage_error(fmt::format("'{}' resolves to {}, outside {} ({}); data files must lie below it{}", sanitized(name, 200),
                                      sanitized(file.string(), 200), data_root.empty() ? "the scene file's folder" : "the --data-root folder",
                                      sanitized(root.string(), 200), data_root.empty() ? " (or allow another folder with --data-root)" : ""));
    const std::string text = read_input_fd(open_below(root, rel, name), sanitized(name, 200), max_data_bytes, "data file");

    csv_columns t;
    t.path = sanitized(name, 200);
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
    while (pos < all.size()) {
        std::size_t end = all.find('\n', pos);
        if (end == std::string_view::npos) end = all.size();
        const std::string_view line = all.substr(pos, end - pos);
        pos = end + 1;
        ++line_no;
        if (trim(line).empty()) {
            // Blank lines only at the end (a trailing newline or two); elsewhere a row is missing.
            if (all.find_first_not_of(" \t\r\n", pos) == std::string_view::npos) break;
            throw usage_error(fmt::format("{}:{}: an empty line among the rows", t.path, line_no));
        }
        split(line, header ? max_data_columns : t.names.size(), cells);
        if (header) {
            if (cells.size() > max_data_columns)
                throw usage_error(fmt::format("{}:{}: {} columns; at most {}", t.path, line_no, cell_count(line), max_data_columns));
            for (auto c : cells) t.names.emplace_back(unquoted(c));
            const auto column = [&](const std::string& col, std::size_t which) {
                std::size_t k = 0;
                while (k < t.names.size() && t.names[k] != col) ++k;
                if (k == t.names.size()) {
                    std::string list;
                    for (std::size_t j = 0; j < t.names.size() && j < 50; ++j) list += (j ? ", " : "") + sanitized(t.names[j], 40);
                    if (t.names.size() > 50) list += fmt::format(" and {} more", t.names.size() - 50);
                    throw missing_column(which, fmt::format("{}: no column '{}'; the header has: {}", t.path, sanitized(col, 40), list));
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
            throw usage_error(fmt::format("{}:{}: {} cells where the header has {} columns", t.path, line_no, cell_count(line), t.names.size()));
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
            const auto c = unquoted(cells[index[w]]);
            double v = 0;
            const auto [ptr, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
            if (c.empty() || ec != std::errc{} || ptr != c.data() + c.size() || !std::isfinite(v))
                throw usage_error(fmt::format("{}:{}: column '{}': '{}' is not a finite number", t.path, line_no,
                                              sanitized(t.names[index[w]]), sanitized(std::string(c))));
            t.columns[w].push_back(v);
        }
    }
    if (header) throw usage_error(fmt::format("{}: the file is empty; expected a header row of column names and rows of numbers", t.path));
    if (rows == 0) throw usage_error(fmt::format("{}: only a header row; expected rows of numbers below it", t.path));
    if (kept == 0) {
        for (std::size_t f = 0; f < where.size(); ++f) {
            if (seen[f].matches > 0) continue;
            std::string list;
            for (std::size_t j = 0; j < seen[f].values.size(); ++j) list += fmt::format("{}\"{}\"", j ? ", " : "", sanitized(seen[f].values[j], 40));
            throw no_rows_kept(fmt::format("{}: no row has {} = \"{}\" (compared exactly); the column holds {}{}", t.path,
                                           sanitized(where[f].column, 40), sanitized(where[f].value, 40), list,
                                           seen[f].values.size() == 12 ? ", ..." : ""));
        }
        std::string both;
        for (std::size_t f = 0; f < where.size(); ++f) both += fmt::format("{}{} = \"{}\"", f ? " and " : "", sanitized(where[f].column, 40), sanitized(where[f].value, 40));
        throw no_rows_kept(fmt::format("{}: no row has {} together; each holds on some rows, never all on one", t.path, both));
    }
    return t;
}

}  // namespace kyvadlo::scene
