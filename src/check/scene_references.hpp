// Scenes against reference images: each figure rendered as PNG, each animation by three key
// frames (first, middle, last), compared with NAME.png in a folder of references, or written
// there as the new reference. What `kyvadlo compare --scenes` and the figure tests run.
#pragma once

#include "compare/metrics.hpp"
#include "scene/scene.hpp"

#include <functional>
#include <string>
#include <vector>

namespace kyvadlo::check {

struct reference_request {
    std::vector<std::string> scenes;  // scene files, or folders whose *.toml are taken
    std::string references;           // folder of NAME.png
    std::string work;                 // rendered images and side-by-side differences go here
    scene::parse_options parse;       // the language, style and data root scenes are read with
    double dpi = 50;                  // PNG resolution; key frames at dpi / 144 of the video's size
    double max_image_pixels = compare::default_max_image_pixels;
    compare::tolerance tol;
    bool update = false;  // rewrite the references from this rendering (the run still fails)
};

// One image's outcome.
struct reference_case {
    std::string name;       // the scene's name, or NAME.frame-NNNNNN
    std::string status;     // ok, DIFFERENT, no reference, reference rewritten
    std::string detail;     // the measure, or what to do
    std::string diff_file;  // expected | difference | actual, when different
    bool passed = false;
};

struct reference_run {
    std::vector<reference_case> cases;
    int failures = 0;
};

// Every scene is parsed before any is rendered (a bad file stops the run before anything is
// written); `on_case` sees each case as it is decided, `on_warning` each warning of a scene (its
// panels', as it is read, then its figure's, as it is rendered).
reference_run check_references(const reference_request& req, const std::function<void(const reference_case&)>& on_case,
                               const std::function<void(const std::string&)>& on_warning);

}  // namespace kyvadlo::check
