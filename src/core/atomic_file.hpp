// Writing an output file so that a reader never sees a partial one: the bytes go to a
// temporary file in the same folder, are flushed to disk, and the file is renamed over the
// target. On any failure the temporary file is removed and an earlier file stays intact.
#pragma once

#include <string>
#include <string_view>

namespace kyvadlo {

// Throws kyvadlo::error naming the path and the system's reason on failure.
void write_file_atomic(const std::string& path, std::string_view bytes);

}  // namespace kyvadlo
