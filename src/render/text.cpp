#include "render/text.hpp"

#include "core/error.hpp"
#include "core/quote.hpp"
#include "render/font_config.hpp"

#include <pango/pangocairo.h>

#include <cmath>
#include <memory>

#include <fmt/format.h>

namespace kyvadlo::render {

namespace {

struct layout_deleter {
    void operator()(PangoLayout* l) const { g_object_unref(l); }
};
using layout_ptr = std::unique_ptr<PangoLayout, layout_deleter>;

// <sub> and <sup> as explicit sizes and rises. Pango 1.50 takes them from the font's OS/2
// table, and CMU Serif's values there make a subscript larger than the text around it.
std::string expand_scripts(std::string_view markup, double size_pt) {
    const long small = std::lround(0.7 * size_pt * PANGO_SCALE);
    const std::string sub = fmt::format("<span size=\"{}\" rise=\"{}\">", small, std::lround(-0.22 * size_pt * PANGO_SCALE));
    const std::string sup = fmt::format("<span size=\"{}\" rise=\"{}\">", small, std::lround(0.38 * size_pt * PANGO_SCALE));
    std::string out;
    out.reserve(markup.size() + 64);
    for (std::size_t i = 0; i < markup.size();) {
        auto starts = [&](std::string_view t) { return markup.substr(i, t.size()) == t; };
        if (starts("<sub>")) { out += sub; i += 5; }
        else if (starts("<sup>")) { out += sup; i += 5; }
        else if (starts("</sub>") || starts("</sup>")) { out += "</span>"; i += 6; }
        else out += markup[i++];
    }
    return out;
}

// One layout per call, with the same font options on every surface so that PNG, SVG and PDF
// lay text out identically: no hinting, no hinted metrics, 72 dpi (1 pt = 1 unit).
layout_ptr make_layout(cairo_t* cr, std::string_view markup, const font& f) {
    load_font_config();
    layout_ptr layout(pango_cairo_create_layout(cr));
    PangoContext* ctx = pango_layout_get_context(layout.get());
    pango_cairo_context_set_resolution(ctx, 72.0);
    cairo_font_options_t* opt = cairo_font_options_create();
    cairo_font_options_set_hint_style(opt, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(opt, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(opt, CAIRO_ANTIALIAS_GRAY);
    pango_cairo_context_set_font_options(ctx, opt);
    cairo_font_options_destroy(opt);
    pango_layout_context_changed(layout.get());
    // "Family, size": the comma keeps Pango from reading family words as style words.
    PangoFontDescription* desc =
        pango_font_description_from_string(fmt::format("{}, {}", f.family, f.size_pt).c_str());
    pango_layout_set_font_description(layout.get(), desc);
    pango_font_description_free(desc);
    const std::string m = expand_scripts(markup, f.size_pt);
    pango_layout_set_markup(layout.get(), m.data(), int(m.size()));
    pango_layout_set_alignment(layout.get(), PANGO_ALIGN_CENTER);  // for multi-line text
    return layout;
}

}  // namespace

namespace {

// Pango turns a huge size into a Cairo error while drawing; sizes, scales, rises and spacings
// are bounded here, where the scene's location is still known.
std::string markup_limit_problem(PangoAttrList* attrs) {
    constexpr double max_pt = 1000;
    std::string why;
    GSList* list = pango_attr_list_get_attributes(attrs);
    for (GSList* l = list; l && why.empty(); l = l->next) {
        const auto* a = static_cast<const PangoAttribute*>(l->data);
        switch (a->klass->type) {
        case PANGO_ATTR_SIZE:
        case PANGO_ATTR_ABSOLUTE_SIZE: {
            const double pt = double(reinterpret_cast<const PangoAttrSize*>(a)->size) / PANGO_SCALE;
            if (!(pt <= max_pt)) why = fmt::format("a font size of {:g} pt; at most {:g}", pt, max_pt);
            break;
        }
        case PANGO_ATTR_FONT_DESC: {
            const double pt = double(pango_font_description_get_size(reinterpret_cast<const PangoAttrFontDesc*>(a)->desc)) / PANGO_SCALE;
            if (!(pt <= max_pt)) why = fmt::format("a font size of {:g} pt; at most {:g}", pt, max_pt);
            break;
        }
        case PANGO_ATTR_SCALE: {
            const double k = reinterpret_cast<const PangoAttrFloat*>(a)->value;
            if (!(k >= 0.01 && k <= 20)) why = fmt::format("a font scale of {:g}; allowed: 0.01 to 20", k);
            break;
        }
        case PANGO_ATTR_RISE:
        case PANGO_ATTR_LETTER_SPACING: {
            const double pt = double(reinterpret_cast<const PangoAttrInt*>(a)->value) / PANGO_SCALE;
            if (!(std::fabs(pt) <= max_pt)) why = fmt::format("a rise or letter spacing of {:g} pt; at most {:g}", pt, max_pt);
            break;
        }
        default: break;
        }
    }
    g_slist_free_full(list, reinterpret_cast<GDestroyNotify>(pango_attribute_destroy));
    return why;
}

}  // namespace

void check_markup(std::string_view markup) {
    GError* err = nullptr;
    PangoAttrList* attrs = nullptr;
    if (!pango_parse_markup(markup.data(), int(markup.size()), 0, &attrs, nullptr, nullptr, &err)) {
        const std::string why = err ? err->message : "unknown error";
        if (err) g_error_free(err);
        throw usage_error(fmt::format("bad text markup '{}': {}", quote_input(markup), why));
    }
    const std::string why = attrs ? markup_limit_problem(attrs) : "";
    if (attrs) pango_attr_list_unref(attrs);
    if (!why.empty())
        throw usage_error(fmt::format("bad text markup '{}': {}", quote_input(markup, 80), why));
}

text_box measure_text(cairo_t* cr, std::string_view markup, const font& f) {
    const layout_ptr layout = make_layout(cr, markup, f);
    PangoRectangle logical;
    pango_layout_get_extents(layout.get(), nullptr, &logical);
    text_box b;
    b.width = double(logical.width) / PANGO_SCALE;
    b.height = double(logical.height) / PANGO_SCALE;
    b.baseline = double(pango_layout_get_baseline(layout.get())) / PANGO_SCALE;
    return b;
}

double digit_height(const std::string& family, double size_pt) {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(surface);
    PangoRectangle ink;
    {
        const layout_ptr layout = make_layout(cr, "0123456789", {family, size_pt});
        pango_layout_get_extents(layout.get(), &ink, nullptr);
    }
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
    return double(ink.height) / PANGO_SCALE;
}

void draw_text(cairo_t* cr, std::string_view markup, const font& f, color fg, double x, double y,
               double anchor_x, double anchor_y, double angle, color background) {
    const layout_ptr layout = make_layout(cr, markup, f);
    PangoRectangle logical;
    pango_layout_get_extents(layout.get(), nullptr, &logical);
    const double w = double(logical.width) / PANGO_SCALE, h = double(logical.height) / PANGO_SCALE;
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -angle);
    cairo_translate(cr, -anchor_x * w, -anchor_y * h);
    if (background.a > 0) {
        const double pad = 0.15 * f.size_pt;
        cairo_set_source_rgba(cr, background.r, background.g, background.b, background.a);
        cairo_rectangle(cr, -pad, -pad * 0.3, w + 2 * pad, h + pad * 0.6);
        cairo_fill(cr);
    }
    cairo_set_source_rgba(cr, fg.r, fg.g, fg.b, fg.a);
    cairo_move_to(cr, 0, 0);
    pango_cairo_show_layout(cr, layout.get());
    cairo_new_path(cr);  // the path is not part of the saved state: leave no current point
    cairo_restore(cr);
}

}  // namespace kyvadlo::render
