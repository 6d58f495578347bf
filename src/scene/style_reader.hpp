// Applying a TOML table of style fields (a style file, or a scene's [style] overrides).
#pragma once

#include "render/style.hpp"
#include "scene/toml_reader.hpp"

#include <string>
#include <vector>

namespace kyvadlo::scene {

const std::vector<std::string>& style_keys();
void apply_style(const table_reader& r, render::style& st);

}  // namespace kyvadlo::scene
