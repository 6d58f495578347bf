#include "render/overlaps.hpp"

#include "render/legend_place.hpp"

#include <algorithm>

namespace kyvadlo::render {

std::vector<figure_overlap> figure_overlaps(const figure& fig, const style& st) {
    using namespace detail;
    const figure_layout layout = lay_out_figure(fig, st);
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
    cairo_t* cr = cairo_create(s);
    std::vector<figure_overlap> out;
    page_marks all;  // every panel's, with the legends as texts, for the page texts
    for (std::size_t i = 0; i < fig.panels.size(); ++i) {
        const panel& p = fig.panels[i];
        if (!p.axes_shown) continue;
        page_marks m = panel_marks(cr, p, layout.plots[i], st);
        if (const rect& box = layout.legends[i].box; box.w > 0) {
            // Beside or above the plot it hides nothing of it.
            if (p.legend != panel::legend_pos::outside_right)
                if (const coverage c = covered(box, m); c.any()) out.push_back({figure_overlap::what::legend, i, c});
            all.texts.push_back(box);
        }
        all.samples.insert(all.samples.end(), m.samples.begin(), m.samples.end());
        all.texts.insert(all.texts.end(), m.texts.begin(), m.texts.end());
    }
    std::vector<std::size_t> still;  // the page texts drawn with the figure
    std::vector<rect> boxes;
    for (std::size_t i = 0; i < fig.texts.size(); ++i)
        if (!fig.texts[i].moving) {
            still.push_back(i);
            boxes.push_back(page_text_bounds(cr, fig, fig.texts[i], st));
        }
    for (std::size_t i = 0; i < still.size(); ++i) {
        coverage c = covered(boxes[i], all);
        for (std::size_t j = 0; j < still.size(); ++j)
            if (j != i && overlaps(boxes[i], boxes[j])) ++c.texts;
        if (c.any()) out.push_back({figure_overlap::what::page_text, still[i], c});
    }
    cairo_destroy(cr);
    cairo_surface_destroy(s);
    return out;
}

}  // namespace kyvadlo::render
