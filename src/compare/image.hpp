// Images for comparison: PNG read as it is; SVG rasterised by librsvg and PDF (first page) by
// poppler at a stated resolution. Pixels are RGB, composited over white.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kyvadlo::compare {

struct image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row-major, 3 bytes a pixel
    std::uint8_t at(int x, int y, int c) const { return rgb[(std::size_t(y) * width + x) * 3 + c]; }
};

// Reads PNG, SVG or PDF by the file's extension; vector formats at `dpi`.
// Throws kyvadlo::usage_error for an unreadable file or an unknown format.
image load_image(const std::string& path, double dpi);

// Writes an image as PNG (atomically).
void save_png(const image& img, const std::string& path);

}  // namespace kyvadlo::compare
