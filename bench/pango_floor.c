/* The floor under a figure's start-up: a program that only lays out one glyph with Pango
 * (bench/startup.sh builds and times it). Built with FLOOR_LINK_ONLY it returns at once, so
 * that its time is the dynamic loading of Pango, Cairo and their libraries alone. */
#include <pango/pangocairo.h>

int main(void) {
#ifndef FLOOR_LINK_ONLY
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(s);
    PangoLayout* l = pango_cairo_create_layout(cr);
    PangoFontDescription* d = pango_font_description_from_string("DejaVu Sans, 10");
    pango_layout_set_font_description(l, d);
    pango_layout_set_text(l, "x", -1);
    PangoRectangle r;
    pango_layout_get_extents(l, NULL, &r);
    return r.width > 0 ? 0 : 1;
#else
    return pango_version() > 0 ? 0 : 1;
#endif
}
