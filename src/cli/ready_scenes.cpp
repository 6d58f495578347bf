#include "cli/ready_scenes.hpp"

#include "cli/cli_values.hpp"

#include <algorithm>

namespace kyvadlo::cli {

namespace fs = std::filesystem;

std::vector<std::string> scenes_of(const fs::path& dir) {
    std::vector<std::string> files;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".toml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::string> gallery_names() {
    std::vector<std::string> names;
    const fs::path dir = data_dir() / "scenes";
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_directory()) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace kyvadlo::cli
