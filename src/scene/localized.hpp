// Text a figure writes in the scene's language: a scene is Czech (cs) or English (en), and each
// text that differs gives both, so no caller compares the language itself.
#pragma once

#include <string>
#include <string_view>

namespace kyvadlo::scene {

struct localized {
    std::string_view cs, en;
    std::string operator()(std::string_view lang) const { return std::string(lang == "cs" ? cs : en); }
};

}  // namespace kyvadlo::scene
