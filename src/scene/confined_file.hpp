// Files a scene names (a data panel's CSV, a style file): found only inside an allowed folder.
// Scenes run in other people's CI, so a scene must not read what lies outside its folder.
#pragma once

#include <string>

namespace kyvadlo::scene {

// Opens `name` as a scene writes it (relative to the scene file's folder), read-only and
// non-blocking, for read_input_fd. Without `root` the file must lie in the scene's folder or
// below: no absolute path, no `..`, no symbolic link leading out. With `root` (--data-root)
// any path is allowed that resolves into that folder. Every component is opened without
// following links (openat, O_NOFOLLOW), so a link planted after the check is refused too.
// Nothing outside is opened. `what` names the file in messages ("data file", "style file").
// Errors are usage_errors without a scene place.
int open_confined(const std::string& scene_file, const std::string& name, const std::string& root, const std::string& what);

}  // namespace kyvadlo::scene
