// Images for comparison: PNG read as it is; SVG rasterised by librsvg and PDF (first page) by
// poppler at a stated resolution. Pixels are RGB, composited over white.
//
// Inputs may be hostile: only regular files are read, each at most max_image_file_bytes; an
// image's pixel count is read from its header (PNG), from librsvg or from poppler and checked
// against the caller's limit before anything is decoded or rasterised; an SVG declaring XML
// entities is refused (entity expansion is a memory bomb); every decoder or rasteriser error,
// out-of-memory included, is a usage_error (exit 2), never an empty image that could "match".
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

inline constexpr double default_max_image_pixels = 1e8;
inline constexpr std::size_t max_image_file_bytes = std::size_t(256) << 20;

// Reads PNG, SVG or PDF by the file's extension; vector formats at `dpi`. An image of more
// than max_pixels pixels (or more than 32767 a side) is refused before it is decoded.
// Throws kyvadlo::usage_error for an unreadable, oversized or unknown file.
image load_image(const std::string& path, double dpi, double max_pixels = default_max_image_pixels);

// The same from bytes in memory; `path` names them (and its extension gives the format).
image decode_image(const std::string& bytes, const std::string& path, double dpi, double max_pixels = default_max_image_pixels);

// Writes an image as PNG (atomically).
void save_png(const image& img, const std::string& path);

}  // namespace kyvadlo::compare
