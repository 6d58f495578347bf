// Panel letters: (a), (b), ... in reading order of the panels' places on the page.
#pragma once

#include <array>
#include <string>
#include <vector>

namespace kyvadlo::scene {

// The letter of each panel, given as [left, top, width, height] fractions of the page, in
// reading order: by top edge, then, for tops within 1e-6 of each other, by left edge. Past
// (z): (aa), (ab), ...
std::vector<std::string> panel_letters(const std::vector<std::array<double, 4>>& positions);

}  // namespace kyvadlo::scene
