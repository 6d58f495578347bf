#include "core/error.hpp"

#include <fmt/format.h>

namespace kyvadlo {

std::string file_loc::str() const {
    if (file.empty()) return "<command line>";
    if (line <= 0) return file;
    if (column <= 0) return fmt::format("{}:{}", file, line);
    return fmt::format("{}:{}:{}", file, line, column);
}

}  // namespace kyvadlo
