#include "core/input_file.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace kyvadlo {

std::string read_input_file(const std::string& path, std::size_t max_bytes, const std::string& what) {
    // A FIFO or a device would block or never end: only regular files are read.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw usage_error(fmt::format("{}: cannot open the {}: {}", path, what, std::strerror(errno)));
    return read_input_fd(fd, path, max_bytes, what);
}

std::string read_input_fd(int fd, const std::string& path, std::size_t max_bytes, const std::string& what) {
    struct stat st {};
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        throw usage_error(fmt::format("{}: the {} is not a regular file", path, what));
    }
    if (std::uintmax_t(st.st_size) > max_bytes) {
        ::close(fd);
        throw usage_error(fmt::format("{}: {} bytes; the {} may have at most {} bytes", path, st.st_size, what, max_bytes));
    }
    std::string out(std::size_t(st.st_size), '\0');
    std::size_t got = 0;
    while (got < out.size()) {
        const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int e = errno;
            ::close(fd);
            throw usage_error(fmt::format("{}: cannot read the {}: {}", path, what, n < 0 ? std::strerror(e) : "the file shrank while read"));
        }
        got += std::size_t(n);
    }
    ::close(fd);
    return out;
}

}  // namespace kyvadlo
