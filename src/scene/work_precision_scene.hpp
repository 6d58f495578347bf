// The work-precision diagram of `kyvadlo bench accuracy` as a scene: its points as a tidy CSV
// and a scene file of data panels that draws them, so that the figure can be restyled, edited
// and rendered again with `kyvadlo render`.
#pragma once

#include "render/style.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace kyvadlo::scene {

// One measured point, kyvadlo's or a peer's.
struct wp_point {
    std::string tool, case_name, method;
    double error = 0, ms = 0;
};

// One panel: a case and its x axis's label (a name and its unit, put in the style's brackets).
struct wp_case {
    std::string name, x_label, x_unit;
};

// Writes work-precision.csv (the points a log-log diagram can show: finite errors in (0, 10)
// and times > 0; errors below the panel's first decade, at most 1e-17, drawn on it) and
// work-precision.toml into `out`: one data panel a case, one curve a tool's method (the
// "auto" points left out), each series in one colour, dash and marker in every panel, and a
// legend panel with all series, on a page that grows with the style's text. `style` is the
// style the scene names and `st` that style, whose dash cycle gives the series' dashes.
// Returns the scene file's path.
std::filesystem::path write_work_precision_scene(const std::vector<wp_case>& cases, const std::vector<wp_point>& points,
                                                 const std::string& style, const render::style& st, const std::filesystem::path& out);

}  // namespace kyvadlo::scene
