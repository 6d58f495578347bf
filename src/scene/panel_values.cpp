#include "scene/panel_values.hpp"

#include "render/text.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace kyvadlo::scene {

std::array<double, 2> read_sweep(const table_reader& r) {
    const auto sw = r.quantities("sweep", quantity::angle);
    if (sw.size() != 2 || !(sw[0] > 0 && sw[1] > sw[0] && sw[1] < 3.14159265358979))
        r.fail("sweep", "expected [from, to] amplitudes with 0 < from < to < 180 deg");
    return {sw[0], sw[1]};
}

void check_markup_at(const table_reader& r, std::string_view key, const std::string& markup) {
    try {
        render::check_markup(markup);
    } catch (const usage_error& e) {
        r.fail(key, e.what());
    }
}

axis_spec read_axis(const table_reader& panel, std::string_view key, quantity q, axis_spec def) {
    auto t = panel.table(key, {"range", "ticks", "label", "scale"});
    if (!t) return def;
    axis_spec a = def;
    if (t->has("range")) {
        const auto r = t->quantities("range", q);
        // Ticks and mapping need a finite span that a double resolves.
        if (r.size() != 2 || !(r[1] > r[0]) || !(std::fabs(r[0]) <= 1e12 && std::fabs(r[1]) <= 1e12) ||
            !(r[1] - r[0] >= 1e-9 * std::max({1e-300, std::fabs(r[0]), std::fabs(r[1])})))
            t->fail("range", "expected [min, max] with min < max, each within ±1e12 and max - min at least 1e-9 of their size");
        a.min = r[0];
        a.max = r[1];
    }
    const std::string ticks = t->choice("ticks", "auto", {"auto", "pi", "degrees"});
    a.ticks = ticks == "pi" ? render::tick_kind::pi : ticks == "degrees" ? render::tick_kind::degrees : render::tick_kind::automatic;
    a.scale = t->choice("scale", "linear", {"linear", "log"}) == "log" ? render::axis_scale::log : render::axis_scale::linear;
    if (a.scale == render::axis_scale::log && !(a.min > 0)) t->fail("range", "a log axis needs min > 0");
    a.label = t->text("label", a.label);
    check_markup_at(*t, "label", a.label);
    return a;
}

render::panel::legend_pos read_legend(const table_reader& r) {
    const std::string v = r.choice("legend", "none", {"none", "top-left", "top-right", "bottom-left", "bottom-right", "outside-right"});
    using lp = render::panel::legend_pos;
    if (v == "top-left") return lp::top_left;
    if (v == "top-right") return lp::top_right;
    if (v == "bottom-left") return lp::bottom_left;
    if (v == "bottom-right") return lp::bottom_right;
    if (v == "outside-right") return lp::outside_right;
    return lp::none;
}

}  // namespace kyvadlo::scene
