// A folder of outputs (a PNG frame sequence) that appears whole or not at all: the files are
// written into a fresh folder beside the destination (an unpredictable name), and commit()
// swaps it in for the destination in one rename. No stale file of a
// longer earlier sequence survives, an interrupted render leaves nothing, and a destination
// that is a link is replaced by the folder, never followed.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <string_view>

namespace kyvadlo {

class staged_folder {
public:
    explicit staged_folder(std::string path);
    ~staged_folder();  // uncommitted: removes the temporary folder and everything in it
    staged_folder(const staged_folder&) = delete;
    staged_folder& operator=(const staged_folder&) = delete;

    // Safe to call from several threads at once; each name once. Throws kyvadlo::error.
    void write(const std::string& name, std::string_view bytes) const;
    // The destination, absent or a folder, link or regular file, is replaced; a device, FIFO
    // or socket there is an error, left as it is. A temporary folder that was moved, removed
    // or emptied of any file while it filled is an error: what it held is lost, and saying
    // so beats reporting a render that exists nowhere.
    void commit();
    const std::string& path() const { return path_; }

private:
    std::string path_, tmp_;
    int dir_fd_ = -1;
    mutable std::atomic<std::size_t> written_{0};
    bool done_ = false;
};

}  // namespace kyvadlo
