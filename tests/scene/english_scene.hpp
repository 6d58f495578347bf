// A scene's text parsed as the scene tests read it: in English, with the project's styles.
#pragma once

#include "render/draw.hpp"
#include "render/surface.hpp"
#include "scene/build_figure.hpp"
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

// Where a kind's example is parsed as if it lay: in scenes/examples/, beside the data files the
// data panel's example reads.
inline std::string example_path(const std::string& kind) {
    return std::string(KYVADLO_SOURCE_DIR) + "/scenes/examples/" + kind + "-example.toml";
}

// A figure scene's SVG as a render writes it (Cairo's ids renumbered).
inline std::string figure_svg(const scene::scene& sc) {
    const render::figure fig = scene::build_figure(sc);
    return render::renumber_svg_ids(render::render_to_bytes(render::format::svg, {sc.width_pt, sc.height_pt, sc.dpi, sc.title},
                                                            [&](cairo_t* cr) { render::draw_figure(cr, fig, sc.style); }));
}

}  // namespace kyvadlo::test
