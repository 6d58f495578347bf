#include "scene/panels/approximation_curves.hpp"

#include "render/series_cycle.hpp"
#include "scene/panels/common.hpp"
#include "scene/toml_reader.hpp"
#include "sim/period.hpp"

#include <algorithm>

namespace kyvadlo::scene::panels {

approximation_look look_of(const std::string& name, const render::style& st) {
    const auto all = sim::period_approximations();
    approximation_look look;
    for (std::size_t i = 0; i < all.size(); ++i)
        if (all[i].name == name) look.index = int(i);
    // The style's colours and dashes but its first (the exact period's), cycled as a panel's
    // series are: the first nc * nd approximations (25 with the thesis style) differ.
    const std::size_t np = st.palette.size(), nd_all = st.dashes.size();
    const std::size_t nc = std::max<std::size_t>(1, np - (np > 0)), nd = std::max<std::size_t>(1, nd_all - (nd_all > 0));
    const render::series_slot slot = render::series_slot_of(nc, nd, look.index);
    const std::size_t colour = np > 1 ? 1 + slot.color : 0, dash = nd_all > 1 ? 1 + slot.dash : 0;
    look.s.series = int(colour);
    if (np > 0) look.s.c = st.palette[colour];
    if (nd_all > 0) look.s.dash_pt = st.dashes[dash];
    static constexpr render::marker_kind kinds[] = {render::marker_kind::circle, render::marker_kind::square,
                                                    render::marker_kind::triangle, render::marker_kind::diamond};
    look.marker = kinds[look.index % 4];
    return look;
}

void read_period_panel(const table_reader& r, panel_spec& p, period_options& own, const sim::model& m, kyvadlo::quantity yq) {
    p.x = read_axis(r, "x", quantity::angle, period_x());
    p.y = read_axis(r, "y", yq, period_y());
    own.approximations = read_approximations(r);
    own.markers = r.boolean(markers_key());
    if (p.x.max >= 3.14159265358979) r.fail("x", "amplitudes must stay below 180 deg");
    if (p.x.min < 0) r.fail("x", "amplitudes must be >= 0");
    if (m.kind != sim::model_kind::simple) r.fail("kind", "period panels need the simple model");
}

void add_approximation_curves(const scene& sc, const period_options& own, const std::vector<double>& amp,
                              const std::function<double(double (*ratio)(double), double a)>& value, render::panel& out) {
    for (const auto& name : own.approximations) {
        const auto look = look_of(name, sc.style);
        render::line_layer l;
        l.s = look.s;
        l.legend = approximation_legend(name, sc.lang);
        render::polyline pl;
        const auto ratio = find_approximation(name).ratio;
        for (double a : amp) pl.push_back({a, value(ratio, a)});
        l.lines.push_back(std::move(pl));
        if (own.markers) {
            // About 12 a curve, staggered so that curves that meet do not stack them.
            const int k = look.index;
            l.marker = look.marker;
            l.marker_every = std::max(1, int(amp.size() / 12));
            l.marker_size_pt = 3.6;
            l.marker_first = (k % 4) * l.marker_every / 4;
        }
        out.layers.emplace_back(std::move(l));
    }
}

}  // namespace kyvadlo::scene::panels
