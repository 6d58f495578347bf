// Data files that a scene names (the data panel's CSV): found only inside an allowed folder
// (confined_file.hpp), read only as a regular file of bounded size, parsed strictly.
#pragma once

#include "core/error.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace kyvadlo::scene {

// What a data file may hold.
inline constexpr std::size_t max_data_bytes = 64u << 20;  // 64 MiB
inline constexpr std::size_t max_data_rows = 2'000'000;   // rows after the header
inline constexpr std::size_t max_data_columns = 1000;

// Columns of a CSV file: the header's names, and the wanted columns, every cell a finite number.
struct csv_columns {
    std::string path;                          // as the scene names it, sanitised, for messages
    std::vector<std::string> names;            // the header's
    std::vector<std::vector<double>> columns;  // one for each wanted name, all as long as the kept rows
};

// Keeps only the rows whose cell in `column` is exactly `value` (a tidy file's `method` or
// `case` column). The cell is compared as the reader has it: spaces and tabs around it and one
// pair of surrounding double quotes removed, then byte for byte (case matters).
struct row_filter {
    std::string column, value;
};

// How a file separates its cells and writes its numbers: a spreadsheet in Czech writes
// "1,5;2,25" (delimiter ';', decimal ',').
struct csv_format {
    char delimiter = ',';  // ',', ';' or '\t'
    char decimal = '.';    // '.' or ','; ',' needs another delimiter
};

// A wanted or filter column the header does not have; the message lists those it has.
// which(): the index in `wanted`, or wanted.size() + the index in the filters.
class missing_column : public usage_error {
public:
    missing_column(std::size_t which, const std::string& what) : usage_error(what), which_(which) {}
    std::size_t which() const { return which_; }

private:
    std::size_t which_;
};

// The filters keep no row; the message says which value no row has and what the column holds.
class no_rows_kept : public usage_error {
public:
    using usage_error::usage_error;
};

// Opens `name` as a scene writes it (relative to the scene file's folder) and reads the columns
// `wanted` of it as CSV: a header row of names, then rows of as many cells, separated and
// written as `format` says.
// The file is found as open_confined finds it (confined_file.hpp). With `where`, only the rows all its filters
// keep are read, and only their wanted cells must be numbers. Errors are usage_errors without
// a scene place.
csv_columns read_data_csv(const std::string& scene_file, const std::string& name, const std::string& data_root,
                          const std::vector<std::string>& wanted, const std::vector<row_filter>& where = {},
                          csv_format format = {});

}  // namespace kyvadlo::scene
