#include "cli/scene_options.hpp"

#include "cli/cli_values.hpp"

namespace kyvadlo::cli {

scene::parse_options scene_options(const std::string& lang, const std::string& style) {
    scene::parse_options po;
    po.lang = lang;
    po.style_override = style;
    po.style_dirs = {(data_dir() / "styles").string()};
    return po;
}

}  // namespace kyvadlo::cli
