#include "compare/image.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/input_file.hpp"
#include "render/surface.hpp"

#include <cairo.h>
#include <librsvg/rsvg.h>
#include <png.h>
#include <poppler.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace kyvadlo::compare {

namespace {

[[noreturn]] void unreadable(const std::string& path, const std::string& why) {
    throw usage_error(fmt::format("cannot read '{}': {}", path, why));
}

struct surface_guard {
    cairo_surface_t* s;
    ~surface_guard() { cairo_surface_destroy(s); }
};

// Cairo ARGB32 (premultiplied, native-endian) over white into RGB. A surface in an error state
// (too large, out of memory, a failed rasterisation) is an error, never a 0 x 0 image.
image from_surface(cairo_surface_t* s, const std::string& path) {
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) unreadable(path, cairo_status_to_string(cairo_surface_status(s)));
    cairo_surface_flush(s);
    image img;
    img.width = cairo_image_surface_get_width(s);
    img.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    if (!d || img.width <= 0 || img.height <= 0) unreadable(path, "the rasteriser gave no pixels");
    img.rgb.resize(std::size_t(img.width) * img.height * 3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const unsigned char* p = d + std::size_t(y) * stride + 4 * std::size_t(x);
            const unsigned a = p[3];
            for (int c = 0; c < 3; ++c)  // premultiplied colour + (1 - alpha) * white
                img.rgb[(std::size_t(y) * img.width + x) * 3 + c] = static_cast<std::uint8_t>(p[2 - c] + (255 - a));
        }
    return img;
}

// Refuses a w x h image over the limit; returns the size in whole pixels.
std::pair<int, int> checked_size(const std::string& path, double w, double h, double max_pixels) {
    if (!(w >= 0.5 && h >= 0.5))
        unreadable(path, fmt::format("the image is {:g} x {:g} pixels: nothing to compare", w, h));
    if (!(w < 32767.5 && h < 32767.5 && w * h <= max_pixels))
        unreadable(path, fmt::format("the image is {:.0f} x {:.0f} pixels; at most {:.3g} pixels and 32767 a side "
                                     "(a lower --dpi, or raise --max-image-pixels)",
                                     w, h, max_pixels));
    return {int(std::lround(w)), int(std::lround(h))};
}

std::uint32_t be32(const std::string& b, std::size_t at) {
    return std::uint32_t(std::uint8_t(b[at])) << 24 | std::uint32_t(std::uint8_t(b[at + 1])) << 16 |
           std::uint32_t(std::uint8_t(b[at + 2])) << 8 | std::uint32_t(std::uint8_t(b[at + 3]));
}

struct png_reader {
    const std::string& bytes;
    std::size_t at = 0;
};

cairo_status_t read_png_bytes(void* closure, unsigned char* data, unsigned int length) {
    auto* r = static_cast<png_reader*>(closure);
    if (r->bytes.size() - r->at < length) return CAIRO_STATUS_READ_ERROR;
    std::memcpy(data, r->bytes.data() + r->at, length);
    r->at += length;
    return CAIRO_STATUS_SUCCESS;
}

// Cairo reports every libpng failure (a bad checksum, a truncated stream) as "out of memory" or a
// read error; libpng's own reader says what is wrong, so a failed file is read once more by it.
std::string png_failure(const std::string& bytes, cairo_status_t st) {
    png_image im{};
    im.version = PNG_IMAGE_VERSION;
    std::string why;
    if (png_image_begin_read_from_memory(&im, bytes.data(), bytes.size())) {
        im.format = PNG_FORMAT_RGBA;
        std::vector<png_byte> px(PNG_IMAGE_SIZE(im));
        if (!png_image_finish_read(&im, nullptr, px.data(), 0, nullptr)) why = im.message;
    } else {
        why = im.message;
    }
    png_image_free(&im);
    if (why.empty()) why = cairo_status_to_string(st);
    return fmt::format("not a valid PNG ({})", why);
}

image decode_png(const std::string& bytes, const std::string& path, double max_pixels) {
    // The signature, then IHDR: its length, its type, width and height (big-endian).
    if (bytes.size() < 33 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0)
        unreadable(path, "not a PNG file");
    checked_size(path, double(be32(bytes, 16)), double(be32(bytes, 20)), max_pixels);
    png_reader r{bytes};
    surface_guard g{cairo_image_surface_create_from_png_stream(read_png_bytes, &r)};
    if (cairo_surface_status(g.s) != CAIRO_STATUS_SUCCESS) unreadable(path, png_failure(bytes, cairo_surface_status(g.s)));
    // Convert any PNG format to ARGB32 first.
    const int w = cairo_image_surface_get_width(g.s), h = cairo_image_surface_get_height(g.s);
    surface_guard argb{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h)};
    if (cairo_surface_status(argb.s) != CAIRO_STATUS_SUCCESS) unreadable(path, cairo_status_to_string(cairo_surface_status(argb.s)));
    cairo_t* cr = cairo_create(argb.s);
    cairo_set_source_surface(cr, g.s, 0, 0);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_paint(cr);
    const cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st != CAIRO_STATUS_SUCCESS) unreadable(path, cairo_status_to_string(st));
    return from_surface(argb.s, path);
}

image decode_svg(const std::string& bytes, const std::string& path, double dpi, double max_pixels) {
    // Entity declarations (the "billion laughs") expand inside librsvg's XML parser before any
    // size is known; kyvadlo's own SVGs and ordinary ones have none.
    if (bytes.find("<!ENTITY") != std::string::npos) unreadable(path, "the SVG declares XML entities, which are not read");
    GError* err = nullptr;
    RsvgHandle* h = rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(bytes.data()), gsize(bytes.size()), &err);
    if (!h) {
        const std::string why = err ? err->message : "librsvg failed";
        if (err) g_error_free(err);
        unreadable(path, why);
    }
    std::unique_ptr<RsvgHandle, void (*)(RsvgHandle*)> handle(h, [](RsvgHandle* p) { g_object_unref(p); });
    rsvg_handle_set_dpi(h, dpi);
    double w_px = 0, h_px = 0;
    if (!rsvg_handle_get_intrinsic_size_in_pixels(h, &w_px, &h_px)) unreadable(path, "the SVG has no intrinsic size");
    const auto [w, hh] = checked_size(path, w_px, h_px, max_pixels);
    surface_guard s{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, hh)};
    if (cairo_surface_status(s.s) != CAIRO_STATUS_SUCCESS) unreadable(path, cairo_status_to_string(cairo_surface_status(s.s)));
    cairo_t* cr = cairo_create(s.s);
    const RsvgRectangle viewport{0, 0, w_px, h_px};
    const bool ok = rsvg_handle_render_document(h, cr, &viewport, &err);
    const cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (!ok) {
        const std::string why = err ? err->message : "librsvg failed";
        if (err) g_error_free(err);
        unreadable(path, why);
    }
    if (st != CAIRO_STATUS_SUCCESS) unreadable(path, cairo_status_to_string(st));
    return from_surface(s.s, path);
}

image decode_pdf(const std::string& bytes, const std::string& path, double dpi, double max_pixels) {
    GError* err = nullptr;
    GBytes* data = g_bytes_new(bytes.data(), bytes.size());
    PopplerDocument* doc = poppler_document_new_from_bytes(data, nullptr, &err);
    g_bytes_unref(data);
    if (!doc) {
        const std::string why = err ? err->message : "poppler failed";
        if (err) g_error_free(err);
        unreadable(path, why);
    }
    std::unique_ptr<PopplerDocument, void (*)(PopplerDocument*)> document(doc, [](PopplerDocument* p) { g_object_unref(p); });
    // Asking a document without pages for its first one makes Poppler print an assertion.
    PopplerPage* page = poppler_document_get_n_pages(doc) > 0 ? poppler_document_get_page(doc, 0) : nullptr;
    if (!page) unreadable(path, "the PDF has no pages");
    std::unique_ptr<PopplerPage, void (*)(PopplerPage*)> first(page, [](PopplerPage* p) { g_object_unref(p); });
    double w_pt = 0, h_pt = 0;
    poppler_page_get_size(page, &w_pt, &h_pt);
    const double k = dpi / 72.0;
    const auto [w, h] = checked_size(path, w_pt * k, h_pt * k, max_pixels);
    surface_guard s{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h)};
    if (cairo_surface_status(s.s) != CAIRO_STATUS_SUCCESS) unreadable(path, cairo_status_to_string(cairo_surface_status(s.s)));
    cairo_t* cr = cairo_create(s.s);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    cairo_scale(cr, k, k);
    poppler_page_render(page, cr);
    const cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (st != CAIRO_STATUS_SUCCESS) unreadable(path, cairo_status_to_string(st));
    return from_surface(s.s, path);
}

}  // namespace

image decode_image(const std::string& bytes, const std::string& path, double dpi, double max_pixels) {
    const std::string ext = std::filesystem::path(path).extension().string();
    try {
        if (ext == ".png") return decode_png(bytes, path, max_pixels);
        if (ext == ".svg") return decode_svg(bytes, path, dpi, max_pixels);
        if (ext == ".pdf") return decode_pdf(bytes, path, dpi, max_pixels);
    } catch (const std::bad_alloc&) {
        unreadable(path, "out of memory while decoding");
    }
    throw usage_error(fmt::format("cannot read '{}': unknown format '{}'; allowed: .png, .svg, .pdf", path, ext));
}

image load_image(const std::string& path, double dpi, double max_pixels) {
    std::string bytes;
    try {
        bytes = read_input_file(path, max_image_file_bytes, "image");
    } catch (const usage_error& e) {
        std::string why = e.what();  // "PATH: why"; said once, as every compare error is said
        if (why.starts_with(path + ": ")) why.erase(0, path.size() + 2);
        unreadable(path, why);
    }
    return decode_image(bytes, path, dpi, max_pixels);
}

void save_png(const image& img, const std::string& path) {
    surface_guard s{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, img.width, img.height)};
    cairo_surface_flush(s.s);
    unsigned char* d = cairo_image_surface_get_data(s.s);
    const int stride = cairo_image_surface_get_stride(s.s);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            unsigned char* p = d + std::size_t(y) * stride + 4 * x;
            p[0] = img.at(x, y, 2);
            p[1] = img.at(x, y, 1);
            p[2] = img.at(x, y, 0);
            p[3] = 255;
        }
    cairo_surface_mark_dirty(s.s);
    write_file_atomic(path, render::encode_png(s.s));
}

}  // namespace kyvadlo::compare
