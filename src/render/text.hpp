// Text with Pango: Unicode and markup (<i>, <sub>, <sup>, <b>), laid out in points.
#pragma once

#include "render/color.hpp"

#include <cairo.h>

#include <string>
#include <string_view>

namespace kyvadlo::render {

struct font {
    std::string family = "CMU Serif";
    double size_pt = 10.0;
};

struct text_box {
    double width = 0, height = 0;  // logical extents, pt
    double baseline = 0;           // from the top, pt
};

// Throws kyvadlo::usage_error when the markup does not parse, with Pango's reason.
void check_markup(std::string_view markup);

text_box measure_text(cairo_t* cr, std::string_view markup, const font& f);

// The inked height of the digits 0-9 in `family` at `size_pt` (about 0.65-0.73 of the size).
double digit_height(const std::string& family, double size_pt);

// Draws markup so that the point (anchor_x, anchor_y) of its box (0..1 each, from the top
// left) lands at (x, y), rotated by angle (radians, counter-clockwise). With a background
// colour whose alpha > 0 a padded box is filled behind the text.
void draw_text(cairo_t* cr, std::string_view markup, const font& f, color fg, double x, double y,
               double anchor_x, double anchor_y, double angle = 0.0, color background = {0, 0, 0, 0});

}  // namespace kyvadlo::render
