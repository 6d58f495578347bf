// Level curves of a sampled function by marching squares, joined into polylines.
#pragma once

#include "render/figure.hpp"

#include <vector>

namespace kyvadlo::render {

// The curves where the grid's function equals `level`, each a polyline in data coordinates
// (closed curves repeat their first point at the end). Saddle cells are resolved by the
// value at the cell centre (the mean of the corners).
std::vector<polyline> contour_lines(const grid2d& g, double level);

// contour_lines of each of `levels`, in their order.
std::vector<std::vector<polyline>> trace_levels(const grid2d& g, const std::vector<double>& levels);

}  // namespace kyvadlo::render
