// kyvadlo compare: image regression testing, one pair of images or a batch of scenes against
// a folder of reference PNGs. Exit status 0: within tolerance, 1: different, 2: error.
#include "check/html_report.hpp"
#include "check/scene_references.hpp"
#include "cli/cli_values.hpp"
#include "cli/commands.hpp"
#include "cli/scene_options.hpp"
#include "cli/render_args.hpp"
#include "cli/warnings.hpp"
#include "compare/image.hpp"
#include "compare/metrics.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/quote.hpp"

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <new>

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
    std::vector<std::string> sets;  // --set KEY=VALUE, for every scene of --scenes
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

void compare_batch(const compare_args& a) {
    check::reference_request req;
    req.scenes = a.scenes;
    req.references = a.references;
    req.work = a.work;
    req.parse = scene_options(a.lang, a.style);
    req.parse.dpi = a.dpi;
    req.parse.data_root = a.data_root;
    req.parse.sets = a.sets;
    req.dpi = a.dpi;
    req.max_image_pixels = a.max_image_pixels;
    req.tol = a.tol;
    const char* env = std::getenv("KYVADLO_UPDATE_REFERENCES");
    req.update = a.update || (env && std::string(env) == "1");
    const auto run = check::check_references(
        req,
        [](const check::reference_case& c) {
            fmt::print("{}: {}{}{}\n", terminal_safe(c.name), c.status, c.detail.empty() ? "" : " — " + terminal_safe(c.detail),
                       c.diff_file.empty() ? "" : fmt::format("\n  expected | difference | actual: {}", terminal_safe(c.diff_file)));
        },
        print_warning);
#include "cli/render_args.hpp"
    if (!a.report.empty()) {
        if (const auto dir = fs::path(a.report).parent_path(); !dir.empty()) create_output_folder(dir.string());
        write_file_atomic(a.report, check::html_report(run, a.tol, a.report));
        fmt::print("report: {}\n", terminal_safe(a.report));
    }
    fmt::print("{} passed, {} failed\n", run.cases.size() - std::size_t(run.failures), run.failures);
    exit_status = run.failures == 0 ? 0 : 1;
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
    add_set_option(*sub, a->sets, "Batch: KEY=VALUE, a scene key set in every scene (as render --set); any number of times");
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
            if (!a->sets.empty() && a->scenes.empty()) throw usage_error("compare --set: only with --scenes (it sets keys of the scenes rendered)");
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
