// The only place that knows file formats: a drawing made against cairo_t* becomes the bytes
// of an SVG, PDF, PNG, PS or EPS file. Output is deterministic: PDF dates are fixed, SVG ids
// are renumbered per document, the PostScript creation date is fixed.
#pragma once

#include <cairo.h>

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace kyvadlo::render {

enum class format { svg, pdf, png, ps, eps };
std::optional<format> parse_format(std::string_view name);
std::string_view extension(format f);
inline constexpr std::string_view format_names = "svg, pdf, png, ps, eps";

struct page {
    double width_pt = 425.0;
    double height_pt = 283.0;
    double dpi = 300.0;  // PNG only: pixels = points * dpi / 72
    std::string title;   // PDF metadata
};

// Draws with `draw` (in points, origin top left) on a surface of format f and returns the
// file's bytes. Throws kyvadlo::error with Cairo's status message if drawing failed.
std::string render_to_bytes(format f, const page& p, const std::function<void(cairo_t*)>& draw);

// PNG bytes of an ARGB32 image surface: RGB when it is opaque, else RGBA; deterministic.
std::string encode_png(cairo_surface_t* image);

// A blank (transparent) ARGB32 image surface for frames drawn over and over, its pixels in huge
// pages where that pays (core/huge_pages.hpp: a 1080p frame's); cairo_surface_destroy frees it.
// Throws where Cairo cannot make it.
cairo_surface_t* frame_surface(int width, int height);

// Renumbers Cairo's process-wide SVG ids (surface12, glyph3-7, clip5, ...) in order of
// first appearance, so a document's bytes do not depend on what was drawn before it.
std::string renumber_svg_ids(std::string_view svg);

}  // namespace kyvadlo::render
