// Writing output files so that a reader never sees a partial one and a planted file cannot
// redirect the write. The bytes go to a temporary file created in the destination's folder
// under an unpredictable name with O_CREAT|O_EXCL|O_NOFOLLOW (mode 0666 less the umask), are
// flushed to disk, and the file is renamed over the destination. On any failure the temporary
// file is removed and an earlier file stays intact.
//
// What is at the destination decides how it is written:
//   absent or a regular file:  replaced by the new file;
//   a symbolic link:           the link itself is replaced (its target is never written),
//                              except /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N,
//                              which name this process's own descriptors and are written to;
//   a device, FIFO or socket:  written to directly, never replaced (a FIFO without a reader is
//                              waited for, interruptibly);
//   a folder:                  an error.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo {

struct file_bytes {
    std::string path;
    std::string_view bytes;
};

// Creates the folder `path` and its parents where missing. Throws kyvadlo::error naming the path
// and the system's reason where it cannot be made (a file or FIFO stands where a folder must).
void create_output_folder(const std::string& path);

// Throws kyvadlo::error naming the path and the system's reason on failure.
void write_file_atomic(const std::string& path, std::string_view bytes);

// All or none: every file is written and flushed before the first is renamed into place, so a
// full disk or an interrupt leaves every earlier file as it was. Two entries naming the same
// path are refused.
void write_files_atomic(const std::vector<file_bytes>& files);

// A file written in pieces (a video): write to fd(), then commit(). Destroyed uncommitted, it
// leaves nothing behind. For a device or FIFO destination the pieces go to an unnamed file in
// the temporary folder (the writer may seek) and are copied to the destination by commit().
class staged_file {
public:
    explicit staged_file(std::string path);
    ~staged_file();
    staged_file(const staged_file&) = delete;
    staged_file& operator=(const staged_file&) = delete;

    int fd() const { return fd_; }
    const std::string& path() const { return path_; }
    void commit();

private:
    std::string path_;
    std::string tmp_;     // the temporary file's name; "" when the destination is written directly
    int fd_ = -1;         // the temporary file, named or not
    bool direct_ = false; // a device, FIFO or own descriptor: copied to by commit()
    bool fifo_ = false;
    int own_fd_ = -1;     // /dev/stdout and the like: this descriptor
    bool done_ = false;
};

// Creates `dir/.NAME.tmp-RANDOM` (O_CREAT|O_EXCL|O_NOFOLLOW, mode 0666 less the umask) and
// returns its descriptor; `tmp` receives its path. Throws kyvadlo::error.
int create_temporary_beside(const std::string& path, std::string& tmp);

// A random name part, 16 hexadecimal digits from the kernel's generator.
std::string random_suffix();

}  // namespace kyvadlo
