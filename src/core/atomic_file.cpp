#include "core/atomic_file.hpp"

#include "core/error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace kyvadlo {

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
    throw error(fmt::format("cannot {} '{}': {}", what, path, std::strerror(err)));
}
}  // namespace

void write_file_atomic(const std::string& path, std::string_view bytes) {
    const std::filesystem::path target(path);
    const std::filesystem::path dir =
        target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string tmpl = (dir / fmt::format(".{}.tmp-XXXXXX", target.filename().string())).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0) fail("create a temporary file beside", path, errno);
    auto abandon = [&](const char* what) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmpl.c_str());
        fail(what, path, err);
    };
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            abandon("write");
        }
        p += n;
        left -= std::size_t(n);
    }
    if (::fchmod(fd, 0644) != 0) abandon("set the permissions of");
    if (::fsync(fd) != 0) abandon("flush");
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmpl.c_str());
        fail("close", path, err);
    }
    if (::rename(tmpl.c_str(), path.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmpl.c_str());
        fail("rename the temporary file to", path, err);
    }
}

}  // namespace kyvadlo
