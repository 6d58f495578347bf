#include "core/atomic_file.hpp"

#include "core/error.hpp"
#include "core/interrupt.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

namespace kyvadlo {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
    throw error(fmt::format("cannot {} '{}': {}", what, path, std::strerror(err)));
}

struct destination {
    bool direct = false;  // written to as it is, not replaced
    bool fifo = false;
    int own_fd = -1;      // a name for one of this process's descriptors
};

// /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N: the descriptor itself is written to,
// at its current offset, as `cmd > file` expects (opening the name again would start at 0).
int own_descriptor(const std::string& path) {
    if (path == "/dev/stdout") return 1;
    if (path == "/dev/stderr") return 2;
    for (std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        if (!path.starts_with(prefix)) continue;
        int n = -1;
        const char* b = path.data() + prefix.size();
        const char* e = path.data() + path.size();
        const auto r = std::from_chars(b, e, n);
        if (r.ec == std::errc() && r.ptr == e && b != e && n >= 0) return n;
    }
    return -1;
}

destination classify(const std::string& path) {
    destination d;
    if (const int fd = own_descriptor(path); fd >= 0) {
        struct stat st{};
        if (::fstat(fd, &st) != 0) fail("write", path, errno);
        d.direct = true;
        d.own_fd = fd;
        return d;
    }
    struct stat st{};
    if (::lstat(path.c_str(), &st) != 0) return d;  // absent (or unreachable: creating it says why)
    if (S_ISLNK(st.st_mode)) {
        // A link elsewhere is replaced, never followed: a planted link cannot redirect the
        // write. Under /dev and /proc links name devices and descriptors the user asked for.
        if (!path.starts_with("/dev/") && !path.starts_with("/proc/")) return d;
        if (::stat(path.c_str(), &st) != 0) fail("write", path, errno);
    } else if (S_ISREG(st.st_mode)) {
        return d;
    }
    if (S_ISDIR(st.st_mode)) throw usage_error(fmt::format("cannot write '{}': it is a folder", path));
    d.direct = true;
    d.fifo = S_ISFIFO(st.st_mode);
    return d;
}

void write_all(int fd, std::string_view bytes, const std::string& path) {
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("write", path, errno);
        }
        p += n;
        left -= std::size_t(n);
    }
}

// A FIFO is opened without blocking and retried until a reader comes, so that a signal still
// ends the wait.
int open_direct(const std::string& path, bool fifo) {
    const int flags = O_WRONLY | O_TRUNC | O_CLOEXEC | O_NOCTTY;
    for (;;) {
        const int fd = ::open(path.c_str(), fifo ? flags | O_NONBLOCK : flags);
        if (fd >= 0) {
            if (fifo) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
            return fd;
        }
        if (errno == EINTR) continue;
        if (fifo && errno == ENXIO) {  // no reader yet
            throw_if_interrupted();
            ::usleep(20'000);
            continue;
        }
        fail("open", path, errno);
    }
}

void write_direct(const std::string& path, const destination& d, std::string_view bytes) {
    if (d.own_fd >= 0) {
        write_all(d.own_fd, bytes, path);
        return;
    }
    const int fd = open_direct(path, d.fifo);
    try {
        write_all(fd, bytes, path);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) fail("close", path, errno);
}

std::string folder_of(const std::string& path) {
    const std::filesystem::path p(path);
    return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

// The renames themselves reach the disk only when their folder is flushed. Some file systems
// refuse fsync on a folder; the files' own data is flushed already.
void sync_folder(const std::string& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

void flush_and_close(int fd, const std::string& path, const std::string& tmp) {
    if (::fsync(fd) != 0) {
        const int err = errno;
        ::close(fd);
        ::unlink(tmp.c_str());
        fail("flush", path, err);
    }
    if (::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        fail("close", path, err);
    }
}

}  // namespace

std::string random_suffix() {
    unsigned char b[8];
    std::size_t got = 0;
    while (got < sizeof b) {
        const ssize_t n = ::getrandom(b + got, sizeof b - got, 0);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw error(fmt::format("cannot draw a random file name: {}", std::strerror(errno)));
        }
        got += std::size_t(n);
    }
    std::string s;
    for (unsigned char c : b) s += fmt::format("{:02x}", c);
    return s;
}

int create_temporary_beside(const std::string& path, std::string& tmp) {
    const std::filesystem::path target(path);
    std::string base = target.filename().string();
    // The temporary name is longer than the destination's: keep it under NAME_MAX (255).
    if (base.size() > 200) base.resize(200);
    const std::filesystem::path dir(folder_of(path));
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = (dir / fmt::format(".{}.tmp-{}", base, random_suffix())).string();
        const int fd = ::open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) {
            tmp = std::move(name);
            return fd;
        }
        if (errno != EEXIST) fail("create a temporary file beside", path, errno);
    }
    fail("create a temporary file beside", path, EEXIST);
}

void create_output_folder(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(path, ec);
    if (!ec) return;
    // The system says only "File exists" or "Not a directory"; say what stands there.
    std::string what = ec.message();
    std::error_code ec2;
    const auto here = fs::symlink_status(path, ec2);
    if (here.type() == fs::file_type::symlink && !fs::exists(path, ec2))
        what = fmt::format("it is a symbolic link to '{}', which does not exist", fs::read_symlink(path, ec2).string());
    else if (here.type() == fs::file_type::regular)
        what = "a file of that name stands there";
    else if (here.type() == fs::file_type::fifo)
        what = "a FIFO of that name stands there";
    throw error(fmt::format("cannot create the output folder '{}': {}", path, what));
}

void write_file_atomic(const std::string& path, std::string_view bytes) { write_files_atomic({{path, bytes}}); }

void write_files_atomic(const std::vector<file_bytes>& files) {
    std::set<std::string> names;
    for (const auto& f : files)
        if (!names.insert(std::filesystem::path(f.path).lexically_normal().string()).second)
            throw usage_error(fmt::format("'{}' would be written twice", f.path));
    struct staged {
        destination d;
        std::string tmp;
    };
    std::vector<staged> st(files.size());
    auto discard = [&] {
        for (auto& s : st)
            if (!s.tmp.empty()) ::unlink(s.tmp.c_str());
    };
    try {
        for (std::size_t i = 0; i < files.size(); ++i) {
            st[i].d = classify(files[i].path);
            if (st[i].d.direct) continue;
            const int fd = create_temporary_beside(files[i].path, st[i].tmp);
            try {
                write_all(fd, files[i].bytes, files[i].path);
            } catch (...) {
                ::close(fd);
                throw;
            }
            flush_and_close(fd, files[i].path, st[i].tmp);
        }
        throw_if_interrupted();  // everything is written: from here on the files are committed
        for (std::size_t i = 0; i < files.size(); ++i)
            if (st[i].d.direct) write_direct(files[i].path, st[i].d, files[i].bytes);
        std::set<std::string> folders;
        for (std::size_t i = 0; i < files.size(); ++i) {
            if (st[i].d.direct) continue;
            if (::rename(st[i].tmp.c_str(), files[i].path.c_str()) != 0) fail("rename the temporary file to", files[i].path, errno);
            st[i].tmp.clear();
            folders.insert(folder_of(files[i].path));
        }
        for (const auto& dir : folders) sync_folder(dir);
    } catch (...) {
        discard();
        throw;
    }
}

staged_file::staged_file(std::string path) : path_(std::move(path)) {
    const destination d = classify(path_);
    if (!d.direct) {
        fd_ = create_temporary_beside(path_, tmp_);
        return;
    }
    direct_ = true;
    fifo_ = d.fifo;
    own_fd_ = d.own_fd;
    // The writer may seek back (a video's index), which a FIFO or a terminal cannot: the bytes
    // wait in an unnamed file, gone with the process whatever happens.
    const char* env = std::getenv("TMPDIR");
    const std::string dir = env && *env ? env : "/tmp";
    fd_ = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd_ < 0) {
        std::string name;
        fd_ = create_temporary_beside((std::filesystem::path(dir) / "kyvadlo").string(), name);
        ::unlink(name.c_str());
    }
}

staged_file::~staged_file() {
    if (done_) return;
    if (fd_ >= 0) ::close(fd_);
    if (!tmp_.empty()) ::unlink(tmp_.c_str());
}

void staged_file::commit() {
    throw_if_interrupted();
    if (!direct_) {
        const int fd = fd_;
        fd_ = -1;
        flush_and_close(fd, path_, tmp_);
        if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
            const int err = errno;
            ::unlink(tmp_.c_str());
            tmp_.clear();
            fail("rename the temporary file to", path_, err);
        }
        tmp_.clear();
        sync_folder(folder_of(path_));
        done_ = true;
        return;
    }
    const int out = own_fd_ >= 0 ? own_fd_ : open_direct(path_, fifo_);
    std::string buf(1 << 16, '\0');
    off_t at = 0;
    try {
        for (;;) {
            const ssize_t n = ::pread(fd_, buf.data(), buf.size(), at);
            if (n < 0) {
                if (errno == EINTR) continue;
                fail("read back the temporary copy of", path_, errno);
            }
            if (n == 0) break;
            write_all(out, std::string_view(buf.data(), std::size_t(n)), path_);
            at += n;
        }
    } catch (...) {
        if (out != own_fd_) ::close(out);
        throw;
    }
    if (out != own_fd_ && ::close(out) != 0) fail("close", path_, errno);
    ::close(fd_);
    fd_ = -1;
    done_ = true;
}

}  // namespace kyvadlo
