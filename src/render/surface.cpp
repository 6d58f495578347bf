#include "render/surface.hpp"

#include "core/error.hpp"

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>

#include <cctype>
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
        const int w = int(std::lround(p.width_pt * scale));
        const int h = int(std::lround(p.height_pt * scale));
        surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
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
        check(cairo_surface_write_to_png_stream(surface, append, &bytes), "writing PNG");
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

}  // namespace kyvadlo::render
