// The ready scenes and styles found in the data folder (cli_values.hpp's data_dir): the
// galleries that `gallery` renders and `list` prints.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kyvadlo::cli {

// The .toml files directly in `dir`, sorted; none when it is not a folder.
std::vector<std::string> scenes_of(const std::filesystem::path& dir);

// The galleries' names: the folders in DATA/scenes, sorted.
std::vector<std::string> gallery_names();

}  // namespace kyvadlo::cli
