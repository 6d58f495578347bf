#include "check/scene_references.hpp"

#include "compare/image.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "scene/animate.hpp"
#include "scene/render_scene.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace kyvadlo::check {

namespace {

namespace fs = std::filesystem;

std::vector<std::string> scene_files(const std::vector<std::string>& given) {
    std::vector<std::string> files;
    for (const auto& s : given) {
        std::error_code ec;
        if (fs::is_directory(s, ec)) {
            for (const auto& e : fs::directory_iterator(s))
                if (e.path().extension() == ".toml") files.push_back(e.path().string());
        } else {
            files.push_back(s);
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The images a scene is compared by: name and rendered file.
std::vector<std::pair<std::string, std::string>> render_cases(const scene::scene& sc, const reference_request& req,
                                                              const std::function<void(const std::string&)>& on_warning) {
    std::vector<std::pair<std::string, std::string>> cases;
    if (!sc.animation) {
        scene::render_request rr;
        rr.out_dir = req.work;
        rr.formats = {render::format::png};
        const auto rep = scene::render_scene(sc, rr);
        for (const auto& w : rep.warnings) on_warning(w);
        cases.emplace_back(sc.name, rep.files.front().path);
        return cases;
    }
    const long long n = sc.video.frames;
    // Key frames are drawn at dpi / 144 of the video's size: the scene's pixel limit applies to
    // them as to a figure's PNG.
    const double k = req.dpi / 144.0, px = sc.video.width * k * sc.video.height * k;
    if (!(px <= req.parse.limits.max_pixels && sc.video.width * k < 32767.5 && sc.video.height * k < 32767.5))
        throw usage_error(fmt::format("{}: key frames of {:.0f} x {:.0f} pixels at {:g} dpi; at most {:.3g} pixels and 32767 a side "
                                      "(a lower --dpi)",
                                      sc.file, sc.video.width * k, sc.video.height * k, req.dpi, req.parse.limits.max_pixels));
    const std::vector<long long> keys{0, n / 2, n - 1};
    const auto pngs = scene::render_animation_frames(sc, keys, k);
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const std::string name = fmt::format("{}.frame-{:06d}", sc.name, keys[i]);
        const std::string file = (fs::path(req.work) / (name + ".png")).string();
        write_file_atomic(file, pngs[i]);
        cases.emplace_back(name, file);
    }
    return cases;
}

reference_case judge(const std::string& name, const std::string& actual, const reference_request& req) {
    reference_case c;
    c.name = name;
    const std::string ref = (fs::path(req.references) / (name + ".png")).string();
    if (req.update) {
        // Like every output: atomic, and a link planted among the references is replaced,
        // never followed.
        std::ifstream in(actual, std::ios::binary);
        std::ostringstream bytes;
        if (!(bytes << in.rdbuf())) throw error(fmt::format("cannot read '{}'", actual));
        write_file_atomic(ref, bytes.str());
        c.status = "reference rewritten";  // and the run still fails
        return c;
    }
    if (!fs::exists(ref)) {
        c.status = "no reference";
        c.detail = ref + " (create the references with --update-references, then check them)";
        return c;
    }
    const auto e = compare::load_image(ref, req.dpi, req.max_image_pixels);
    const auto x = compare::load_image(actual, req.dpi, req.max_image_pixels);
    const auto r = compare::compare_images(e, x, req.tol);
    c.detail = r.same_size ? r.summary() : fmt::format("sizes differ: reference {}x{}, rendered {}x{}", e.width, e.height, x.width, x.height);
    if (r.within) {
        c.status = "ok";
        c.passed = true;
        return c;
    }
    c.status = "DIFFERENT";
    c.diff_file = (fs::path(req.work) / (name + ".diff.png")).string();
    // Drawn at 100 dpi at least: a figure's labels are read there, not at 50 dpi.
    compare::save_png(compare::side_by_side(e, x, req.tol.threshold, int(std::ceil(100 / req.dpi - 1e-9))), c.diff_file);
    return c;
}

}  // namespace

reference_run check_references(const reference_request& req, const std::function<void(const reference_case&)>& on_case,
                               const std::function<void(const std::string&)>& on_warning) {
    if (req.references.empty()) throw usage_error("compare --scenes needs --references DIR");
    const auto files = scene_files(req.scenes);
    if (files.empty()) throw usage_error("compare --scenes: no scene files found");
    std::vector<scene::scene> scenes;
    for (const auto& f : files) {
        scenes.push_back(scene::parse_scene_file(f, req.parse));
        for (const auto& p : scenes.back().panels)
            for (const auto& w : p.warnings) on_warning(w);
    }
    create_output_folder(req.work);
    if (req.update) create_output_folder(req.references);
    reference_run run;
    for (const auto& sc : scenes)
        for (const auto& [name, actual] : render_cases(sc, req, on_warning)) {
            run.cases.push_back(judge(name, actual, req));
            if (!run.cases.back().passed) ++run.failures;
            on_case(run.cases.back());
        }
    return run;
}

}  // namespace kyvadlo::check
