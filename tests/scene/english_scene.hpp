// A scene's text parsed as the scene tests read it: in English, with the project's styles.
#pragma once

#include "scene/scene.hpp"

#include <string>

namespace kyvadlo::test {

// `name` is the file name its messages give.
inline scene::scene parse_english(const std::string& text, const std::string& name) {
    scene::parse_options o;
    o.lang = "en";
    o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return scene::parse_scene_text(text, name, o);
}

}  // namespace kyvadlo::test
