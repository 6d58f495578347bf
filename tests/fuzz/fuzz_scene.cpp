// libFuzzer target: any bytes as a scene file. The parser must either return a scene or throw
// kyvadlo::error (a usage error with file:line:column); a crash, a sanitizer report, a hang or
// any other exception is a finding.
#include "core/error.hpp"
#include "scene/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const kyvadlo::scene::parse_options opt = [] {
        kyvadlo::scene::parse_options o;
        o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
        return o;
    }();
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const auto sc = kyvadlo::scene::parse_scene_text(text, "fuzz.toml", opt);
        // A scene that parses has panels (the later stages rely on it).
        if (sc.panels.empty()) __builtin_trap();
    } catch (const kyvadlo::error&) {
    }
    return 0;
}
