// libFuzzer target: any bytes as a scene file, and a scene that parses is rendered whole - a
// figure as a PNG at 10 dpi, an animation's first and last frames at most 64 pixels wide -
// under small limits (10^5 integration steps, 60 frames). Rendering must succeed or throw
// kyvadlo::error; a crash, a sanitizer report, a hang or any other exception is a finding.
#include "core/error.hpp"
#include "render/draw.hpp"
#include "render/surface.hpp"
#include "scene/animate.hpp"
#include "scene/build_figure.hpp"
#include "scene/overlap_warnings.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const kyvadlo::scene::parse_options opt = [] {
        kyvadlo::scene::parse_options o;
        o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
        o.dpi = 10;
        o.limits.max_steps = 1e5;
        o.limits.max_frames = 60;
        o.limits.max_pixels = 1e6;
        return o;
    }();
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const auto sc = kyvadlo::scene::parse_scene_text(text, "fuzz.toml", opt);
        if (sc.animation) {
            const double scale = std::min(1.0, 64.0 / sc.video.width);
            const auto pngs = kyvadlo::scene::render_animation_frames(sc, {0, sc.video.frames - 1}, scale);
            if (pngs.size() != 2 || pngs[0].empty()) __builtin_trap();
        } else {
            const auto fig = kyvadlo::scene::build_figure(sc);
            (void)kyvadlo::scene::overlap_warnings(sc, fig);  // as render_scene runs it, beside the drawing
            const std::string png = kyvadlo::render::render_to_bytes(kyvadlo::render::format::png, {sc.width_pt, sc.height_pt, sc.dpi, sc.title},
                                                                     [&](cairo_t* cr) { kyvadlo::render::draw_figure(cr, fig, sc.style); });
            if (png.empty()) __builtin_trap();
        }
    } catch (const kyvadlo::error&) {
    }
    return 0;
}
