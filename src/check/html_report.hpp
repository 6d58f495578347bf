// The HTML page of a reference check: a row an image, and the side-by-side picture of every
// failure, linked relative to the page.
#pragma once

#include "check/scene_references.hpp"

#include <string>

namespace kyvadlo::check {

// The page for `run`, to be written at `page_path` (links to the difference images are made
// relative to its folder).
std::string html_report(const reference_run& run, const compare::tolerance& tol, const std::string& page_path);

}  // namespace kyvadlo::check
