// Reading a file that may be hostile: only a regular file, only up to a size, every failure a
// usage_error (exit 2) that names the file.
#pragma once

#include <cstddef>
#include <string>

namespace kyvadlo {

// The bytes of a regular file of at most max_bytes; anything else (missing, a FIFO, a device,
// too large, a name the file system refuses) is a usage_error naming the file and `what` it is.
std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& what);
// The same for a file already opened (read-only, O_NONBLOCK); closes fd. `path` names it.
std::string read_input_fd(int fd, const std::string& path, std::size_t max_bytes, const std::string& what);

}  // namespace kyvadlo
