#include "scene/render_scene.hpp"

#include "core/atomic_file.hpp"
#include "render/draw.hpp"
#include "scene/build_figure.hpp"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

namespace kyvadlo::scene {

render_report render_scene(const scene& sc, const render_request& req) {
    using clock = std::chrono::steady_clock;
    render_report rep;
    const auto t0 = clock::now();
    const render::figure fig = build_figure(sc);
    const auto t1 = clock::now();
    std::error_code ec;
    std::filesystem::create_directories(req.out_dir, ec);
    if (ec) throw error(fmt::format("cannot create the output folder '{}': {}", req.out_dir, ec.message()));
    render::page pg{sc.width_pt, sc.height_pt, sc.dpi, sc.title};
    for (const auto f : req.formats.empty() ? sc.formats : req.formats) {
        const std::string bytes = render::render_to_bytes(f, pg, [&](cairo_t* cr) { render::draw_figure(cr, fig, sc.style); });
        const std::string path = (std::filesystem::path(req.out_dir) / fmt::format("{}.{}", sc.name, render::extension(f))).string();
        write_file_atomic(path, bytes);
        rep.files.push_back({path, bytes.size()});
    }
    rep.build_seconds = std::chrono::duration<double>(t1 - t0).count();
    rep.draw_seconds = std::chrono::duration<double>(clock::now() - t1).count();
    return rep;
}

}  // namespace kyvadlo::scene
