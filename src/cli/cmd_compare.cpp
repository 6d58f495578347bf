// kyvadlo compare: image regression testing, one pair of images or a batch of scenes against
// a folder of reference PNGs. Exit status 0: within tolerance, 1: different, 2: error.
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/warnings.hpp"
#include "compare/image.hpp"
#include "compare/metrics.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/quote.hpp"
#include "core/interrupt.hpp"
#include "scene/animate.hpp"
#include "scene/render_scene.hpp"
#include "scene/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <new>
#include <sstream>

#include <fmt/format.h>

namespace kyvadlo::cli {


namespace {

namespace fs = std::filesystem;

struct compare_args {
    std::string expected, actual, diff;
    std::vector<std::string> scenes;
    std::string references, work = "output/compare", report, style = "test", lang = "cs", data_root;
    double dpi = 50;
    double max_image_pixels = compare::default_max_image_pixels;
    compare::tolerance tol;
    double max_rms = -1;
    bool update = false;
    bool strict = false;  // warnings end the batch with exit status 1
};

void compare_pair(const compare_args& a) {
    if (a.expected.empty() || a.actual.empty())
        throw usage_error("compare: give EXPECTED and ACTUAL images, or --scenes and --references for a batch");
    // Where the difference goes is checked before minutes of decoding, not after.
    if (!a.diff.empty()) {
        std::error_code ec;
        const fs::path parent = fs::path(a.diff).has_parent_path() ? fs::path(a.diff).parent_path() : fs::path(".");
        if (fs::is_directory(a.diff, ec))
            throw usage_error(fmt::format("--diff '{}' is a folder; name the PNG file to write", a.diff));
        if (!fs::is_directory(parent, ec))
            throw usage_error(fmt::format("--diff '{}': the folder '{}' does not exist", a.diff, parent.string()));
    }
    const auto e = compare::load_image(a.expected, a.dpi, a.max_image_pixels);
    const auto x = compare::load_image(a.actual, a.dpi, a.max_image_pixels);
    const auto r = compare::compare_images(e, x, a.tol);
    if (!r.same_size)
        fmt::print("different: sizes differ: expected {}x{}, actual {}x{}\n", e.width, e.height, x.width, x.height);
    else
        fmt::print("{}: {}\n", r.within ? "within tolerance" : "different", r.summary());
    if (!a.diff.empty() && (!r.within || !r.same_size)) {
        compare::save_png(compare::side_by_side(e, x, a.tol.threshold), a.diff);
        fmt::print("expected | difference | actual: {}\n", terminal_safe(a.diff));
    }
    exit_status = r.within ? 0 : 1;
}

// A relative file path as a link: every byte but letters, digits and -._~/ percent-encoded (a
// control character, '%', '#', '?', quotes), and "./" in front so that no scheme ("javascript:")
// can begin it.
std::string url_path(const std::string& path) {
    std::string o = "./";
    for (const char c : path) {
        const auto u = static_cast<unsigned char>(c);
        if (std::isalnum(u) && u < 0x80) o += c;
        else if (c == '-' || c == '.' || c == '_' || c == '~' || c == '/') o += c;
        else o += fmt::format("%{:02X}", unsigned(u));
    }
    return o;
}

// Text and attribute values alike: a scene name is the user's, and quotes would end an attribute;
// control characters are escaped as in messages.
std::string html_escape(const std::string& text) {
    std::string o;
    for (char c : terminal_safe(text)) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '"') o += "&quot;";
        else if (c == '\'') o += "&#39;";
        else o += c;
    }
    return o;
}

void compare_batch(const compare_args& a) {
    if (a.references.empty()) throw usage_error("compare --scenes needs --references DIR");
    std::vector<std::string> files;
    for (const auto& s : a.scenes) {
        std::error_code ec;
        if (fs::is_directory(s, ec)) {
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
    po.data_root = a.data_root;
    std::vector<scene::scene> scenes;
    for (const auto& f : files) {
        scenes.push_back(scene::parse_scene_file(f, po));
        for (const auto& p : scenes.back().panels)
            for (const auto& w : p.warnings) print_warning(w);
    }
    create_output_folder(a.work);
    if (update) create_output_folder(a.references);
    int failures = 0, total = 0;
    std::string rows;
    for (const auto& sc : scenes) {
        // A figure is compared as its PNG; an animation by three key frames (first, middle, last).
        std::vector<std::pair<std::string, std::string>> cases;  // name, rendered file
        if (sc.animation) {
            const long long n = sc.video.frames;
            // Key frames are drawn at --dpi / 144 of the video's size: the scene's pixel limit
            // applies to them as to a figure's PNG.
            const double k = a.dpi / 144.0, px = sc.video.width * k * sc.video.height * k;
            if (!(px <= po.limits.max_pixels && sc.video.width * k < 32767.5 && sc.video.height * k < 32767.5))
                throw usage_error(fmt::format("{}: key frames of {:.0f} x {:.0f} pixels at {:g} dpi; at most {:.3g} pixels and 32767 a side "
                                              "(a lower --dpi)",
                                              sc.file, sc.video.width * k, sc.video.height * k, a.dpi, po.limits.max_pixels));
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
            const auto rep = scene::render_scene(sc, req);
            for (const auto& w : rep.warnings) print_warning(w);
            cases.emplace_back(sc.name, rep.files.front().path);
        }
        for (const auto& [name, actual] : cases) {
            const std::string ref = (fs::path(a.references) / (name + ".png")).string();
            std::string status, detail, diff_file;
            if (update) {
                // Like every output: atomic, and a link planted among the references is
                // replaced, never followed.
                std::ifstream in(actual, std::ios::binary);
                std::ostringstream bytes;
                if (!(bytes << in.rdbuf())) throw error(fmt::format("cannot read '{}'", actual));
                write_file_atomic(ref, bytes.str());
                status = "reference rewritten";
                ++failures;  // a run that rewrites references still fails
            } else if (!fs::exists(ref)) {
                status = "no reference";
                detail = ref + " (create the references with --update-references, then check them)";
                ++failures;
            } else {
                const auto e = compare::load_image(ref, a.dpi, a.max_image_pixels);
                const auto x = compare::load_image(actual, a.dpi, a.max_image_pixels);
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
            fmt::print("{}: {}{}{}\n", terminal_safe(name), status, detail.empty() ? "" : " — " + terminal_safe(detail),
                       diff_file.empty() ? "" : fmt::format("\n  expected | difference | actual: {}", terminal_safe(diff_file)));
            rows += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td></tr>\n", html_escape(name), html_escape(status), html_escape(detail));
            if (!diff_file.empty())
                rows += fmt::format("<tr><td colspan=\"3\"><img src=\"{}\" alt=\"expected | difference | actual\"></td></tr>\n",
                                    url_path(fs::relative(diff_file, a.report.empty() ? fs::path(a.work) : fs::absolute(a.report).parent_path()).string()));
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
        if (const auto dir = fs::path(a.report).parent_path(); !dir.empty()) create_output_folder(dir.string());
        write_file_atomic(a.report, html);
        fmt::print("report: {}\n", terminal_safe(a.report));
    }
    fmt::print("{} passed, {} failed\n", total - failures, failures);
    exit_status = failures == 0 ? 0 : 1;
    finish_strict(a.strict);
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
    sub->add_option("--data-root", a->data_root, "Batch: data panels' CSV files and a scene's style file may lie anywhere below this "
                                                  "folder (default: only in the scene file's folder or below)");
    sub->add_flag("--strict", a->strict, "Batch: exit with status 1 when a scene printed a warning (for CI)");
    sub->add_flag("--update-references", a->update,
                  "Batch: rewrite the references from this rendering (the run still fails; also KYVADLO_UPDATE_REFERENCES=1)");
    sub->add_option("--max-image-pixels", a->max_image_pixels,
                    "Refuse to decode an image (PNG, or SVG and PDF at --dpi) of more pixels; checked before decoding")
        ->check(in_range(1, 1.1e9))
        ->capture_default_str();
    sub->callback([a] {
        a->tol.max_rms = a->max_rms;
        // Exit status 1 means "different" and nothing else: every failure to compare, a file
        // that cannot be written or memory that runs out included, is an error (2).
        try {
            if (!a->scenes.empty()) compare_batch(*a);
            else compare_pair(*a);
        } catch (const usage_error&) {
            throw;
        } catch (const interrupted&) {
            throw;
        } catch (const std::bad_alloc&) {
            throw usage_error("compare: out of memory (a smaller image, or a lower --dpi or --max-image-pixels)");
        } catch (const std::exception& e) {
            throw usage_error(fmt::format("compare: {}", e.what()));
        }
    });
}

}  // namespace kyvadlo::cli
