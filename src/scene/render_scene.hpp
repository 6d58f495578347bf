// Rendering a scene to its output files, each written atomically.
#pragma once

#include "render/surface.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace kyvadlo::scene {

struct render_request {
    std::string out_dir = "output";
    std::vector<render::format> formats;  // empty: the scene's own
    int threads = 1;                      // formats drawn concurrently (the bytes do not depend on it)
};

struct rendered_file {
    std::string path;
    std::size_t bytes = 0;
};

struct render_report {
    std::vector<rendered_file> files;
    double build_seconds = 0;   // simulation and figure description
    double draw_seconds = 0;    // drawing and encoding all formats
    std::vector<std::string> notes;  // what the figure's builder reports (render::figure::notes)
    std::vector<std::string> warnings;  // what did not come out as the scene asked (render::figure::warnings)
};

render_report render_scene(const scene& sc, const render_request& req);

}  // namespace kyvadlo::scene
