#include "scene/render_scene.hpp"

#include "core/atomic_file.hpp"
#include "core/interrupt.hpp"
#include "render/draw.hpp"
#include "scene/build_figure.hpp"
#include "scene/overlap_warnings.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <thread>
#include <filesystem>

#include <fmt/format.h>

namespace kyvadlo::scene {

render_report render_scene(const scene& sc, const render_request& req) {
    using clock = std::chrono::steady_clock;
    render_report rep;
    const auto t0 = clock::now();
    const render::figure fig = build_figure(sc);
    const auto t1 = clock::now();
    create_output_folder(req.out_dir);
    render::page pg{sc.width_pt, sc.height_pt, sc.dpi, sc.title};
    // The figure is described (and its physics computed) once; each format draws it.
    auto formats = req.formats.empty() ? sc.formats : req.formats;
    // A format named twice is one file: drawn and written once.
    for (std::size_t k = 1; k < formats.size(); ++k)
        if (std::find(formats.begin(), formats.begin() + long(k), formats[k]) != formats.begin() + long(k)) formats.erase(formats.begin() + long(k--));
    std::vector<std::string> bytes(formats.size());
    std::vector<std::string> overlaps;
    // The tasks beside each other, the longest first so that it starts at once: a PNG
    // (rasterised and deflated) before the vector formats; the overlap warnings, which only
    // read the figure, among them. Task `formats.size()` is the warnings'.
    std::vector<std::size_t> order(formats.size() + 1);
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const auto rank = [&](std::size_t k) { return k == formats.size() ? 1 : formats[k] == render::format::png ? 0 : 2; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
    std::vector<std::exception_ptr> failures(order.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < order.size(); i = next++) {
            if (interrupt_requested()) break;  // a big page's background alone takes a second
            const std::size_t k = order[i];
            try {
                if (k == formats.size()) overlaps = overlap_warnings(sc, fig);
                else bytes[k] = render::figure_bytes(formats[k], pg, fig, sc.style);
            } catch (...) {
                failures[k] = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min<int>(req.threads, int(order.size())); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    for (const auto& f : failures)
        if (f) std::rethrow_exception(f);
    throw_if_interrupted();  // before anything of this scene is written
    // Every format of the scene is replaced, or none is (a full disk leaves the old set whole).
    std::vector<file_bytes> out;
    for (std::size_t k = 0; k < formats.size(); ++k) {
        out.push_back({(std::filesystem::path(req.out_dir) / fmt::format("{}.{}", sc.name, render::extension(formats[k]))).string(), bytes[k]});
        rep.files.push_back({out.back().path, bytes[k].size()});
    }
    write_files_atomic(out);
    rep.notes = fig.notes;
    rep.warnings = fig.warnings;
    rep.warnings.insert(rep.warnings.end(), overlaps.begin(), overlaps.end());
    rep.build_seconds = std::chrono::duration<double>(t1 - t0).count();
    rep.draw_seconds = std::chrono::duration<double>(clock::now() - t1).count();
    return rep;
}

}  // namespace kyvadlo::scene
