#include "compare/image.hpp"

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "render/surface.hpp"

#include <cairo.h>
#include <librsvg/rsvg.h>
#include <poppler.h>

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

namespace kyvadlo::compare {

namespace {

// Cairo ARGB32 (premultiplied, native-endian) over white into RGB.
image from_surface(cairo_surface_t* s) {
    cairo_surface_flush(s);
    image img;
    img.width = cairo_image_surface_get_width(s);
    img.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    img.rgb.resize(std::size_t(img.width) * img.height * 3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const unsigned char* p = d + std::size_t(y) * stride + 4 * x;
            const unsigned a = p[3];
            for (int c = 0; c < 3; ++c)  // premultiplied colour + (1 - alpha) * white
                img.rgb[(std::size_t(y) * img.width + x) * 3 + c] = static_cast<std::uint8_t>(p[2 - c] + (255 - a));
        }
    return img;
}

[[noreturn]] void unreadable(const std::string& path, const std::string& why) {
    throw usage_error(fmt::format("cannot read '{}': {}", path, why));
}

struct surface_guard {
    cairo_surface_t* s;
    ~surface_guard() { cairo_surface_destroy(s); }
};

}  // namespace

image load_image(const std::string& path, double dpi) {
    if (!std::filesystem::exists(path)) unreadable(path, "no such file");
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".png") {
        surface_guard g{cairo_image_surface_create_from_png(path.c_str())};
        if (cairo_surface_status(g.s) != CAIRO_STATUS_SUCCESS) unreadable(path, cairo_status_to_string(cairo_surface_status(g.s)));
        // Convert any PNG format to ARGB32 first.
        const int w = cairo_image_surface_get_width(g.s), h = cairo_image_surface_get_height(g.s);
        surface_guard argb{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h)};
        cairo_t* cr = cairo_create(argb.s);
        cairo_set_source_surface(cr, g.s, 0, 0);
        cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
        cairo_paint(cr);
        cairo_destroy(cr);
        return from_surface(argb.s);
    }
    if (ext == ".svg") {
        GError* err = nullptr;
        RsvgHandle* h = rsvg_handle_new_from_file(path.c_str(), &err);
        if (!h) {
            const std::string why = err ? err->message : "librsvg failed";
            if (err) g_error_free(err);
            unreadable(path, why);
        }
        rsvg_handle_set_dpi(h, dpi);
        double w_px = 0, h_px = 0;
        if (!rsvg_handle_get_intrinsic_size_in_pixels(h, &w_px, &h_px)) {
            g_object_unref(h);
            unreadable(path, "the SVG has no intrinsic size");
        }
        surface_guard s{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(std::lround(w_px)), int(std::lround(h_px)))};
        cairo_t* cr = cairo_create(s.s);
        const RsvgRectangle viewport{0, 0, w_px, h_px};
        const bool ok = rsvg_handle_render_document(h, cr, &viewport, &err);
        cairo_destroy(cr);
        g_object_unref(h);
        if (!ok) {
            const std::string why = err ? err->message : "librsvg failed";
            if (err) g_error_free(err);
            unreadable(path, why);
        }
        return from_surface(s.s);
    }
    if (ext == ".pdf") {
        GError* err = nullptr;
        const std::string uri = "file://" + std::filesystem::absolute(path).string();
        PopplerDocument* doc = poppler_document_new_from_file(uri.c_str(), nullptr, &err);
        if (!doc) {
            const std::string why = err ? err->message : "poppler failed";
            if (err) g_error_free(err);
            unreadable(path, why);
        }
        PopplerPage* page = poppler_document_get_page(doc, 0);
        if (!page) {
            g_object_unref(doc);
            unreadable(path, "the PDF has no pages");
        }
        double w_pt = 0, h_pt = 0;
        poppler_page_get_size(page, &w_pt, &h_pt);
        const double k = dpi / 72.0;
        surface_guard s{cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(std::lround(w_pt * k)), int(std::lround(h_pt * k)))};
        cairo_t* cr = cairo_create(s.s);
        cairo_set_source_rgb(cr, 1, 1, 1);
        cairo_paint(cr);
        cairo_scale(cr, k, k);
        poppler_page_render(page, cr);
        cairo_destroy(cr);
        g_object_unref(page);
        g_object_unref(doc);
        return from_surface(s.s);
    }
    throw usage_error(fmt::format("cannot read '{}': unknown format '{}'; allowed: .png, .svg, .pdf", path, ext));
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
