// kyvadlo list: the ready galleries, their scenes and the styles. It reads only folder names,
// so `kyvadlo` answers it itself, without loading the drawing stage.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/ready_scenes.hpp"

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::cli {

void add_list_command(CLI::App& app) {
    namespace fs = std::filesystem;
    auto* list = app.add_subcommand("list", "List the ready galleries, their scenes, and the styles");
    list->callback([] {
        for (const auto& name : gallery_names()) {
            fmt::print("gallery {}:\n", name);
            for (const auto& f : scenes_of(data_dir() / "scenes" / name)) fmt::print("  {}\n", fs::path(f).stem().string());
        }
        fmt::print("styles:");
        std::vector<std::string> styles;
        for (const auto& f : scenes_of(data_dir() / "styles")) styles.push_back(fs::path(f).stem().string());
        fmt::print(" {}\n", fmt::join(styles, ", "));
    });
}

}  // namespace kyvadlo::cli
