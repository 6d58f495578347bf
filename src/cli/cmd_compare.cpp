// kyvadlo compare: image regression testing, one pair of images or a batch of scenes against
// a folder of reference PNGs. Exit status 0: within tolerance, 1: different, 2: error.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "compare/image.hpp"
#include "compare/metrics.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "scene/animate.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

namespace kyvadlo::cli {


namespace {

namespace fs = std::filesystem;

struct compare_args {
    std::string expected, actual, diff;
    std::vector<std::string> scenes;
    std::string references, work = "output/compare", report, style = "test", lang = "cs";
    double dpi = 50;
    compare::tolerance tol;
    double max_rms = -1;
    bool update = false;
};

void compare_pair(const compare_args& a) {
    if (a.expected.empty() || a.actual.empty())
        throw usage_error("compare: give EXPECTED and ACTUAL images, or --scenes and --references for a batch");
    const auto e = compare::load_image(a.expected, a.dpi);
    const auto x = compare::load_image(a.actual, a.dpi);
    const auto r = compare::compare_images(e, x, a.tol);
    if (!r.same_size)
        fmt::print("different: sizes differ: expected {}x{}, actual {}x{}\n", e.width, e.height, x.width, x.height);
    else
        fmt::print("{}: {}\n", r.within ? "within tolerance" : "different", r.summary());
    if (!a.diff.empty() && (!r.within || !r.same_size)) {
        compare::save_png(compare::side_by_side(e, x, a.tol.threshold), a.diff);
        fmt::print("expected | difference | actual: {}\n", a.diff);
    }
    exit_status = r.within ? 0 : 1;
}

std::string html_escape(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else o += c;
    }
    return o;
}

void compare_batch(const compare_args& a) {
    if (a.references.empty()) throw usage_error("compare --scenes needs --references DIR");
    std::vector<std::string> files;
    for (const auto& s : a.scenes) {
        if (fs::is_directory(s)) {
            for (const auto& e : fs::directory_iterator(s))
                if (e.path().extension() == ".toml") files.push_back(e.path().string());
        } else {
            files.push_back(s);
        }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw usage_error("compare --scenes: no scene files found");
    const bool update = a.update || (std::getenv("KYVADLO_UPDATE_REFERENCES") && std::string(std::getenv("KYVADLO_UPDATE_REFERENCES")) == "1");
    scene::parse_options po;
    po.lang = a.lang;
    po.style_override = a.style;
    po.style_dirs = {(data_dir() / "styles").string()};
    po.dpi = a.dpi;
    std::vector<scene::scene> scenes;
    for (const auto& f : files) scenes.push_back(scene::parse_scene_file(f, po));
    fs::create_directories(a.work);
    if (update) fs::create_directories(a.references);
    int failures = 0, total = 0;
    std::string rows;
    for (const auto& sc : scenes) {
        // A figure is compared as its PNG; an animation by three key frames (first, middle, last).
        std::vector<std::pair<std::string, std::string>> cases;  // name, rendered file
        if (sc.animation) {
            const long long n = sc.video.frames;
            const std::vector<long long> keys{0, n / 2, n - 1};
            const auto pngs = scene::render_animation_frames(sc, keys, a.dpi / 144.0);
            for (std::size_t i = 0; i < keys.size(); ++i) {
                const std::string name = fmt::format("{}.frame-{:06d}", sc.name, keys[i]);
                const std::string file = (fs::path(a.work) / (name + ".png")).string();
                write_file_atomic(file, pngs[i]);
                cases.emplace_back(name, file);
            }
        } else {
            scene::render_request req;
            req.out_dir = a.work;
            req.formats = {render::format::png};
            cases.emplace_back(sc.name, scene::render_scene(sc, req).files.front().path);
        }
        for (const auto& [name, actual] : cases) {
            const std::string ref = (fs::path(a.references) / (name + ".png")).string();
            std::string status, detail, diff_file;
            if (update) {
                fs::copy_file(actual, ref, fs::copy_options::overwrite_existing);
                status = "reference rewritten";
                ++failures;  // a run that rewrites references still fails
            } else if (!fs::exists(ref)) {
                status = "no reference";
                detail = ref;
                ++failures;
            } else {
                const auto e = compare::load_image(ref, a.dpi);
                const auto x = compare::load_image(actual, a.dpi);
                const auto r = compare::compare_images(e, x, a.tol);
                detail = r.same_size ? r.summary() : fmt::format("sizes differ: reference {}x{}, rendered {}x{}", e.width, e.height, x.width, x.height);
                if (r.within) {
                    status = "ok";
                } else {
                    status = "DIFFERENT";
                    ++failures;
                    diff_file = (fs::path(a.work) / (name + ".diff.png")).string();
                    compare::save_png(compare::side_by_side(e, x, a.tol.threshold), diff_file);
                }
            }
            ++total;
            fmt::print("{}: {}{}{}\n", name, status, detail.empty() ? "" : " — " + detail,
                       diff_file.empty() ? "" : fmt::format("\n  expected | difference | actual: {}", diff_file));
            rows += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", html_escape(name), html_escape(status), html_escape(detail));
            if (!diff_file.empty())
                rows += fmt::format("<tr><td colspan=\"3\"><img src=\"{}\" alt=\"expected | difference | actual\"></td></tr>\n",
                                    html_escape(fs::relative(diff_file, a.report.empty() ? fs::path(a.work) : fs::absolute(a.report).parent_path()).string()));
        }
    }
    if (!a.report.empty()) {
        const std::string html = fmt::format(
            "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>kyvadlo compare</title>"
            "<style>body{{font-family:sans-serif}} td{{padding:2px 8px}} img{{max-width:100%}}</style></head><body>\n"
            "<h1>kyvadlo compare: {} image(s), {} failure(s)</h1>\n<p>threshold {} per channel, at most {} pixel(s) over it{}</p>\n"
            "<table>\n<tr><th>scene</th><th>status</th><th>measure</th></tr>\n{}</table>\n</body></html>\n",
            total, failures, a.tol.threshold, a.tol.max_pixels,
            a.tol.max_rms >= 0 ? fmt::format(", RMS at most {}", a.tol.max_rms) : "", rows);
        write_file_atomic(a.report, html);
        fmt::print("report: {}\n", a.report);
    }
    fmt::print("{} passed, {} failed\n", total - failures, failures);
    exit_status = failures == 0 ? 0 : 1;
}

}  // namespace

void add_compare_command(CLI::App& app) {
    auto a = std::make_shared<compare_args>();
    auto* sub = app.add_subcommand(
        "compare", "Compare images (PNG; SVG and PDF rasterised first) or a batch of scenes against reference PNGs. "
                   "Exit status 0: within tolerance, 1: different, 2: error");
    sub->add_option("expected", a->expected, "Expected image (.png, .svg, .pdf)");
    sub->add_option("actual", a->actual, "Actual image (.png, .svg, .pdf)");
    sub->add_option("--threshold", a->tol.threshold, "A pixel differs when a channel differs by more than this (0-255)")
        ->check(CLI::Range(0, 255))->capture_default_str();
    sub->add_option("--max-pixels", a->tol.max_pixels, "Differing pixels allowed")->check(CLI::NonNegativeNumber)->capture_default_str();
    sub->add_option("--max-rms", a->max_rms, "Largest RMS difference allowed (0-255 scale; default: not checked)")->check(in_range(0, 255));
    sub->add_option("--diff", a->diff, "Write expected | difference | actual side by side here when they differ");
    sub->add_option("--dpi", a->dpi, "Resolution for rasterising SVG and PDF, and for rendering scenes")->check(in_range(10, 2400))->capture_default_str();
    sub->add_option("--scenes", a->scenes, "Batch: scene files or folders of them, rendered as PNG and compared")->expected(1, 1000);
    sub->add_option("--references", a->references, "Batch: folder of reference PNGs (NAME.png)");
    sub->add_option("-o,--output", a->work, "Batch: folder for rendered images and side-by-side differences")->capture_default_str();
    sub->add_option("--report", a->report, "Batch: write an HTML report with the side-by-side images of every failure");
    sub->add_option("--style", a->style, "Batch: style to render in (the frozen test style by default)")->capture_default_str();
    sub->add_option("--lang", a->lang, "Batch: language of the labels")->capture_default_str();
    sub->add_flag("--update-references", a->update,
                  "Batch: rewrite the references from this rendering (the run still fails; also KYVADLO_UPDATE_REFERENCES=1)");
    sub->callback([a] {
        a->tol.max_rms = a->max_rms;
        if (!a->scenes.empty()) compare_batch(*a);
        else compare_pair(*a);
    });
}

}  // namespace kyvadlo::cli
