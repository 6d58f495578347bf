#include "render/surface.hpp"

#include "core/error.hpp"
#include "core/huge_pages.hpp"

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>

#include <png.h>

#include <cctype>
#include <vector>
#include <cmath>
#include <map>

#include <fmt/format.h>

namespace kyvadlo::render {

std::optional<format> parse_format(std::string_view name) {
    for (auto f : {format::svg, format::pdf, format::png, format::ps, format::eps})
        if (extension(f) == name) return f;
    return std::nullopt;
}

std::string_view extension(format f) {
    switch (f) {
    case format::svg: return "svg";
    case format::pdf: return "pdf";
    case format::png: return "png";
    case format::ps: return "ps";
    case format::eps: return "eps";
    }
    return "?";
}

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t st, std::string_view what) {
    if (st != CAIRO_STATUS_SUCCESS)
        throw error(fmt::format("cairo: {}: {}", what, cairo_status_to_string(st)));
}

}  // namespace

// PNG through libpng rather than cairo_surface_write_to_png_stream: opaque images are written
// as RGB (no alpha channel), with compression level 2 and no filter, over twice as fast as
// Cairo's writer for 300 dpi figures. Figures are long runs of one colour, which deflate's
// matches take whole: over the thesis gallery no filter takes a fifth fewer instructions than
// the Up filter and gives 7 % smaller files; levels 3 to 6 cost more for 2-13 % less.
std::string encode_png(cairo_surface_t* img) {
    const int w = cairo_image_surface_get_width(img), h = cairo_image_surface_get_height(img);
    const int stride = cairo_image_surface_get_stride(img);
    const unsigned char* data = cairo_image_surface_get_data(img);
    bool opaque = true;
    for (int y = 0; y < h && opaque; ++y)
        for (int x = 0; x < w; ++x)
            if (data[std::size_t(y) * std::size_t(stride) + 4 * std::size_t(x) + 3] != 255) {  // past 2^31 bytes in 64 bits
                opaque = false;
                break;
            }
    std::string out;
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        throw error("png: cannot create the encoder");
    }
    std::vector<unsigned char> row(std::size_t(w) * 4);
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw error("png: encoding failed");
    }
    png_set_write_fn(png, &out, [](png_structp p, png_bytep bytes, png_size_t n) {
        static_cast<std::string*>(png_get_io_ptr(p))->append(reinterpret_cast<const char*>(bytes), n);
    }, nullptr);
    png_set_IHDR(png, info, png_uint_32(w), png_uint_32(h), 8, opaque ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 2);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_write_info(png, info);
    for (int y = 0; y < h; ++y) {
        // Cairo's ARGB32 is native-endian premultiplied: bytes B, G, R, A on little-endian.
        const unsigned char* src = data + std::size_t(y) * std::size_t(stride);
        unsigned char* dst = row.data();
        for (int x = 0; x < w; ++x, src += 4) {
            const unsigned a = src[3];
            auto unpremultiply = [a](unsigned c) { return a == 255 ? c : a == 0 ? 0u : (c * 255 + a / 2) / a; };
            *dst++ = static_cast<unsigned char>(unpremultiply(src[2]));
            *dst++ = static_cast<unsigned char>(unpremultiply(src[1]));
            *dst++ = static_cast<unsigned char>(unpremultiply(src[0]));
            if (!opaque) *dst++ = static_cast<unsigned char>(a);
        }
        png_write_row(png, row.data());
    }
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

namespace {

// PostScript carries "%%CreationDate: <now>"; replace it with a fixed date.
std::string fix_ps_date(std::string ps) {
    const std::string key = "%%CreationDate: ";
    const auto pos = ps.find(key);
    if (pos != std::string::npos) {
        const auto end = ps.find('\n', pos);
        ps.replace(pos, end - pos, key + "(20150601000000)");
    }
    return ps;
}

}  // namespace

std::string renumber_svg_ids(std::string_view svg) {
    // Ids cairo 1.16 generates: a prefix and a number, optionally "-number" for glyphs.
    static const char* const prefixes[] = {"surface", "glyph", "clip", "mask", "pattern",
                                           "image", "linear", "radial", "source", "filter"};
    std::map<std::string, std::map<std::string, int>> seen;  // prefix -> old number -> new
    std::string out;
    out.reserve(svg.size());
    std::size_t i = 0;
    while (i < svg.size()) {
        bool replaced = false;
        // An id token starts after a delimiter: '"', '#', '(' or a space.
        if (i > 0 && (svg[i - 1] == '"' || svg[i - 1] == '#' || svg[i - 1] == '(')) {
            for (const char* p : prefixes) {
                const std::string_view pre(p);
                if (svg.substr(i, pre.size()) != pre) continue;
                std::size_t j = i + pre.size();
                const std::size_t num_start = j;
                while (j < svg.size() && std::isdigit(static_cast<unsigned char>(svg[j]))) ++j;
                if (j == num_start) break;
                const std::string old(svg.substr(num_start, j - num_start));
                auto& table = seen[std::string(pre)];
                const auto it = table.try_emplace(old, int(table.size())).first;
                out.append(pre);
                out.append(std::to_string(it->second));
                i = j;
                replaced = true;
                break;
            }
        }
        if (!replaced) out.push_back(svg[i++]);
    }
    return out;
}

std::string render_to_bytes(format f, const page& p, const std::function<void(cairo_t*)>& draw) {
    std::string bytes;
    cairo_surface_t* surface = nullptr;
    double scale = 1.0;
    switch (f) {
    case format::svg:
        surface = cairo_svg_surface_create_for_stream(append, &bytes, p.width_pt, p.height_pt);
        cairo_svg_surface_restrict_to_version(surface, CAIRO_SVG_VERSION_1_1);
        break;
    case format::pdf:
        surface = cairo_pdf_surface_create_for_stream(append, &bytes, p.width_pt, p.height_pt);
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATE_DATE, "2015-06-01T00:00:00Z");
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_MOD_DATE, "2015-06-01T00:00:00Z");
        cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_CREATOR, "kyvadlo");
        if (!p.title.empty()) cairo_pdf_surface_set_metadata(surface, CAIRO_PDF_METADATA_TITLE, p.title.c_str());
        break;
    case format::ps:
    case format::eps:
        surface = cairo_ps_surface_create_for_stream(append, &bytes, p.width_pt, p.height_pt);
        cairo_ps_surface_set_eps(surface, f == format::eps);
        break;
    case format::png: {
        scale = p.dpi / 72.0;
        // Cairo's image surfaces hold at most 32767 pixels a side; say so rather than Cairo's
        // "invalid size".
        if (!(p.width_pt * scale >= 0.5 && p.height_pt * scale >= 0.5 && p.width_pt * scale < 32767.5 && p.height_pt * scale < 32767.5))
            throw usage_error(fmt::format("a PNG of {:.0f} x {:.0f} pixels; each side may have 1 to 32767 (lower the dpi or the size)",
                                          p.width_pt * scale, p.height_pt * scale));
        const int w = int(std::lround(p.width_pt * scale));
        const int h = int(std::lround(p.height_pt * scale));
        // In huge pages where the kernel gives them: a 300 dpi page's 8 MB faulted in 4 KB
        // pages as Cairo paints its background cost a fifth of the figure's time.
        surface = frame_surface(w, h);
        break;
    }
    }
    check(cairo_surface_status(surface), "creating the surface");
    cairo_t* cr = cairo_create(surface);
    cairo_scale(cr, scale, scale);
    try {
        draw(cr);
    } catch (...) {
        cairo_destroy(cr);
        cairo_surface_destroy(surface);
        throw;
    }
    const cairo_status_t st = cairo_status(cr);
    cairo_destroy(cr);
    if (f == format::png && st == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(surface);
        bytes = encode_png(surface);
    }
    cairo_surface_finish(surface);
    const cairo_status_t sst = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    check(st, "drawing");
    check(sst, "finishing the surface");
    if (f == format::svg) return renumber_svg_ids(bytes);
    if (f == format::ps || f == format::eps) return fix_ps_date(std::move(bytes));
    return bytes;
}

namespace {
struct pixels {
    void* data;
    std::size_t bytes;
};
const cairo_user_data_key_t pixels_key{};
}  // namespace

cairo_surface_t* frame_surface(int width, int height) {
    const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, width);
    if (stride < 0 || width <= 0 || height <= 0) throw error(fmt::format("cairo: no {}x{} image surface", width, height));
    auto* px = new pixels{nullptr, std::size_t(stride) * std::size_t(height)};
    try {
        px->data = huge_pages_allocate(px->bytes);
    } catch (...) {
        delete px;
        throw;
    }
    cairo_surface_t* s = cairo_image_surface_create_for_data(static_cast<unsigned char*>(px->data), CAIRO_FORMAT_ARGB32, width, height, stride);
    auto release = [](void* p) {
        auto* q = static_cast<pixels*>(p);
        huge_pages_free(q->data, q->bytes);
        delete q;
    };
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS ||
        cairo_surface_set_user_data(s, &pixels_key, px, release) != CAIRO_STATUS_SUCCESS) {
        const std::string why = cairo_status_to_string(cairo_surface_status(s));
        cairo_surface_destroy(s);
        release(px);
        throw error(fmt::format("cairo: a {}x{} image surface: {}", width, height, why));
    }
    return s;
}

}  // namespace kyvadlo::render
