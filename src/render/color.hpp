// Colours and perceptual colour maps.
#pragma once

#include <array>
#include <string_view>

namespace kyvadlo::render {

struct color {
    double r = 0.0, g = 0.0, b = 0.0, a = 1.0;  // each in [0, 1]
};

// A colour from "#rrggbb" or "#rrggbbaa"; false when the text is not such a colour.
bool parse_color(std::string_view text, color& out);

// WCAG 2's relative luminance of an opaque colour, and the contrast ratio of two (1 to 21).
double relative_luminance(color c);
double contrast_ratio(color a, color b);
// c, moved towards black or white (away from the background) only as far as it needs for what
// it shows at `alpha` over `bg` to reach `ratio` against bg; its alpha kept.
color with_contrast(color c, color bg, double alpha, double ratio);

// Perceptual colour maps sampled at t in [0, 1].
enum class colormap { viridis, cividis, grey };
color sample(colormap map, double t);
bool parse_colormap(std::string_view name, colormap& out);

}  // namespace kyvadlo::render
