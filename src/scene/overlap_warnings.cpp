#include "scene/overlap_warnings.hpp"

#include "render/overlaps.hpp"

#include <string>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {
// "about 35 pt of curve and 1 text": what a box covers, as a warning says it.
std::string what_is_covered(const render::coverage& c) {
    std::string out;
    if (c.samples > 0) out = fmt::format("about {} pt of curve", c.samples);
    if (c.texts > 0) out += fmt::format("{}{} {}", out.empty() ? "" : " and ", c.texts, c.texts == 1 ? "text" : "texts");
    return out;
}
}  // namespace

std::vector<std::string> overlap_warnings(const scene& sc, const render::figure& fig) {
    std::vector<std::string> out;
    // The page texts drawn with the figure are the scene's untimed ones, in order.
    std::vector<const text_spec*> texts;
    for (const auto& t : sc.texts)
        if (!t.timed) texts.push_back(&t);
    for (const auto& o : render::figure_overlaps(fig, sc.style)) {
        if (o.which == render::figure_overlap::what::legend) {
            const panel_spec& p = sc.panels.at(o.index);
            out.push_back(fmt::format("{}: legend: the legend covers {} of [[panel]] {}; give legend = \"best\" (the place "
                                               "that covers the least), another corner, or \"outside-right\"",
                                               p.legend_loc.str(), what_is_covered(o.c), o.index + 1));
        } else if (o.index < texts.size()) {
            out.push_back(fmt::format("{}: [[text]]: the text covers {} (curves, annotations, legends or other texts); move "
                                               "its position",
                                               texts[o.index]->loc.str(), what_is_covered(o.c)));
        }
    }
    return out;
}

}  // namespace kyvadlo::scene
