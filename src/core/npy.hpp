// NumPy's .npy format (version 1.0) for tables of doubles: a structured array, one named field
// a column, little-endian float64, which numpy.load reads with nothing else installed.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace kyvadlo {

// The .npy bytes of `rows` records of `columns.size()` fields; `values` holds them row by row
// (rows * columns.size() doubles). Column names must be non-empty ASCII without quotes or
// backslashes (kyvadlo's own names are).
std::string encode_npy(std::span<const std::string_view> columns, std::span<const double> values);

}  // namespace kyvadlo
