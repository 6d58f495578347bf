#include "scene/confined_file.hpp"

#include "core/error.hpp"
#include "core/quote.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace fs = std::filesystem;

namespace {

// The canonical `p` (links resolved), or a usage_error saying why not.
fs::path canonical_of(const fs::path& p, const std::string& shown, const std::string& what) {
    std::error_code ec;
    fs::path c = fs::canonical(p, ec);
    if (ec) throw usage_error(fmt::format("{}: cannot find the {}: {}", quote_input(shown), what, ec.message()));
    return c;
}

// Opens `rel` (no links, no . or ..) below the folder `root` one component at a time, never
// following a link: one that appears after the canonical path was found is refused.
int open_below(const fs::path& root, const fs::path& rel, const std::string& shown, const std::string& what) {
    int dir = ::open(root.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir < 0) throw usage_error(fmt::format("{}: cannot open its folder: {}", quote_input(shown), std::strerror(errno)));
    std::vector<std::string> parts;
    for (const auto& c : rel) parts.push_back(c.string());
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const bool last = i + 1 == parts.size();
        const int fd = ::openat(dir, parts[i].c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC | (last ? O_NONBLOCK : O_DIRECTORY));
        const int e = errno;
        ::close(dir);
        if (fd < 0)
            throw usage_error(fmt::format("{}: cannot open the {}: {}", quote_input(shown), what,
                                          e == ELOOP ? "a symbolic link appeared on its path" : std::strerror(e)));
        dir = fd;
    }
    return dir;
}

}  // namespace

int open_confined(const std::string& scene_file, const std::string& name, const std::string& root_dir, const std::string& what) {
    const fs::path given(name);
    if (name.empty()) throw usage_error(fmt::format("an empty {} name", what));
    if (name.find('\0') != std::string::npos) throw usage_error(fmt::format("a {} name with a NUL byte", what));
    const std::string allowed = fmt::format("a {} must lie in the scene file's folder or below (or allow another folder with --data-root)", what);
    if (root_dir.empty()) {
        if (given.is_absolute()) throw usage_error(fmt::format("'{}' is an absolute path; {}", quote_input(name), allowed));
        for (const auto& c : given)
            if (c == "..") throw usage_error(fmt::format("'{}' has a '..' component; {}", quote_input(name), allowed));
    }
    const fs::path scene_dir = fs::absolute(fs::path(scene_file)).parent_path();
    const fs::path root = canonical_of(root_dir.empty() ? scene_dir : fs::path(root_dir), root_dir.empty() ? scene_dir.string() : root_dir,
                                       root_dir.empty() ? "scene file's folder" : "--data-root folder");
    const fs::path file = canonical_of(given.is_absolute() ? given : scene_dir / given, name, what);
    const fs::path rel = file.lexically_relative(root);
    if (rel.empty() || *rel.begin() == ".." || rel == ".")
        throw usage_error(fmt::format("'{}' resolves to {}, outside {} ({}); a {} must lie below it{}", quote_input(name), quote_input(file.string()),
                                      root_dir.empty() ? "the scene file's folder" : "the --data-root folder", quote_input(root.string()), what,
                                      root_dir.empty() ? " (or allow another folder with --data-root)" : ""));
    return open_below(root, rel, name, what);
}

}  // namespace kyvadlo::scene
