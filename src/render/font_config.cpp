#include "render/font_config.hpp"

#include <fontconfig/fontconfig.h>

#include <mutex>

namespace kyvadlo::render {

namespace {

bool has_cache_dir(FcConfig* config) {
    FcStrList* dirs = FcConfigGetCacheDirs(config);
    const bool any = dirs && FcStrListNext(dirs) != nullptr;
    if (dirs) FcStrListDone(dirs);
    return any;
}

}  // namespace

void load_font_config() {
    static std::once_flag once;
    std::call_once(once, [] {
        FcConfig* config = FcConfigCreate();
        if (!config) return;
        // FcInitLoadOwnConfigAndFonts's steps, less the parse of the unused templates.
        if (FcConfigParseAndLoad(config, nullptr, FcTrue) && has_cache_dir(config) && FcConfigBuildFonts(config))
            FcConfigSetCurrent(config);  // which holds its own reference
        FcConfigDestroy(config);
    });
}

}  // namespace kyvadlo::render
