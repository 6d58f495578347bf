#include "core/staged_folder.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace kyvadlo {

namespace fs = std::filesystem;

namespace {
[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
    throw error(fmt::format("cannot {} '{}': {}", what, path, std::strerror(err)));
}

std::string beside(const std::string& path, const char* kind) {
    const fs::path p(path);
    std::string base = p.filename().string();
    if (base.size() > 200) base.resize(200);  // under NAME_MAX with what is added
    return ((p.has_parent_path() ? p.parent_path() : fs::path(".")) / fmt::format(".{}.{}-{}", base, kind, random_suffix())).string();
}
}  // namespace

staged_folder::staged_folder(std::string path) : path_(std::move(path)) {
    // A trailing '/' would make the folder's name empty.
    while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
    for (int attempt = 0;; ++attempt) {
        std::string name = beside(path_, "tmp");
        // Mode 0777 less the umask, as mkdir makes any folder: a file planted in it while it
        // fills makes that frame's creation fail (O_EXCL), it cannot redirect it.
        if (::mkdir(name.c_str(), 0777) == 0) {
            tmp_ = std::move(name);
            break;
        }
        if (errno != EEXIST || attempt == 99) fail("create a temporary folder beside", path_, errno);
    }
    dir_fd_ = ::open(tmp_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (dir_fd_ < 0) {
        const int err = errno;
        ::rmdir(tmp_.c_str());
        fail("open the temporary folder beside", path_, err);
    }
}

staged_folder::~staged_folder() {
    if (dir_fd_ >= 0) ::close(dir_fd_);
    if (done_) return;
    std::error_code ec;
    fs::remove_all(tmp_, ec);
}

void staged_folder::write(const std::string& name, std::string_view bytes) const {
    const std::string shown = (fs::path(path_) / name).string();
    const int fd = ::openat(dir_fd_, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) fail("create", shown, errno);
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int err = errno;
            ::close(fd);
            fail("write", shown, err);
        }
        p += n;
        left -= std::size_t(n);
    }
    if (::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        fail("flush", shown, err);
    }
    if (::close(fd) != 0) fail("close", shown, errno);
    ++written_;
}

namespace {
bool same_inode(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

std::size_t entries(int dir_fd) {
    const int fd = ::openat(dir_fd, ".", O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return 0;
    DIR* d = ::fdopendir(fd);
    if (!d) {
        ::close(fd);
        return 0;
    }
    std::size_t n = 0;
    while (const dirent* e = ::readdir(d))
        if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) ++n;
    ::closedir(d);
    return n;
}
}  // namespace

void staged_folder::commit() {
    throw_if_interrupted();
    if (::fsync(dir_fd_) != 0 && errno != EINVAL) fail("flush", path_, errno);
    // The files went in through the folder's descriptor; the renames below go by name, so the
    // name must still be that folder, whole.
    struct stat own{}, named{};
    const std::size_t held = entries(dir_fd_), written = written_.load();
    if (::fstat(dir_fd_, &own) != 0 || own.st_nlink == 0 || ::lstat(tmp_.c_str(), &named) != 0 || !same_inode(own, named) ||
        held != written)
        throw error(fmt::format("cannot write '{}': its temporary folder '{}' was moved, removed or changed while the "
                                "render filled it ({} of {} files left); nothing was written",
                                path_, tmp_, held, written));
    struct stat st{};
    if (::lstat(path_.c_str(), &st) != 0) {
        if (errno != ENOENT) fail("replace", path_, errno);
        if (::rename(tmp_.c_str(), path_.c_str()) != 0) fail("rename the temporary folder to", path_, errno);
        done_ = true;
    } else {
        if (!S_ISDIR(st.st_mode) && !S_ISLNK(st.st_mode) && !S_ISREG(st.st_mode))
            throw error(fmt::format("cannot replace '{}': it is neither a folder, a link nor a file", path_));
        // One atomic exchange: the new folder at the destination, the old one (or the link, not
        // what it points to) under the temporary name, removed next.
        std::string old = tmp_;
        if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, path_.c_str(), RENAME_EXCHANGE) != 0) {
            if (errno != EINVAL && errno != ENOSYS) fail("replace", path_, errno);
            // A file system without the exchange: two renames, the old one moved aside first.
            old = beside(path_, "old");
            if (::rename(path_.c_str(), old.c_str()) != 0) fail("move aside", path_, errno);
            if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
                const int err = errno;
                ::rename(old.c_str(), path_.c_str());
                fail("rename the temporary folder to", path_, err);
            }
        }
        done_ = true;
        std::error_code ec;
        fs::remove_all(old, ec);  // never follows links: a link's target stays untouched
    }
    if (::lstat(path_.c_str(), &named) != 0 || !same_inode(own, named))
        throw error(fmt::format("cannot write '{}': the folder was replaced as it was renamed into place", path_));
    const fs::path parent = fs::path(path_).has_parent_path() ? fs::path(path_).parent_path() : fs::path(".");
    if (const int fd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

}  // namespace kyvadlo
