// Period against amplitude (Figure 4.3) and the relative errors of the approximations
// (Figure 4.4 and the log-scale comparison of every approximation).
#include "scene/build_figure.hpp"
#include "sim/period.hpp"

#include <cmath>
#include <limits>
#include <algorithm>
#include <map>

namespace kyvadlo::scene::detail {

namespace {

const sim::period_approximation& find_approximation(const std::string& name) {
    for (const auto& a : sim::period_approximations())
        if (a.name == name) return a;
    return sim::period_approximations().front();  // names were validated by the parser
}

// Legend text of an approximation in the scene's language.
std::string legend(const std::string& name, const std::string& lang) {
    const bool cs = lang == "cs";
    static const std::map<std::string, std::pair<std::string, std::string>> text{
        {"T0", {"<i>T</i><sub>0</sub>", "<i>T</i><sub>0</sub>"}},
        {"bernoulli", {"<i>T</i><sub>BR</sub>", "<i>T</i><sub>BR</sub>"}},
        {"lima-arun", {"<i>T</i><sub>log</sub>", "<i>T</i><sub>log</sub>"}},
        {"series-2", {"řada, 2 členy", "series, 2 terms"}},
        {"series-3", {"řada, 3 členy", "series, 3 terms"}},
        {"series-5", {"řada, 5 členů", "series, 5 terms"}},
        {"series-10", {"řada, 10 členů", "series, 10 terms"}},
        {"kidd-fogg", {"Kidd–Fogg", "Kidd–Fogg"}},
        {"ganley", {"Ganley", "Ganley"}},
        {"molina", {"Molina", "Molina"}},
        {"agm-1", {"AGM, 1 krok", "AGM, 1 step"}},
        {"agm-2", {"AGM, 2 kroky", "AGM, 2 steps"}},
        {"log-asymptote", {"ln(4/cos(<i>φ</i><sub>0</sub>/2))", "ln(4/cos(<i>φ</i><sub>0</sub>/2))"}},
    };
    const auto it = text.find(name);
    if (it == text.end()) return name;
    return cs ? it->second.first : it->second.second;
}

// Markers for the k-th approximation: a different shape each, about 12 along the curve,
// staggered so that curves that meet do not stack their markers.
void set_markers(render::line_layer& l, const panel_spec& p, int k, std::size_t n_points) {
    if (!p.markers) return;
    static constexpr render::marker_kind kinds[] = {render::marker_kind::circle, render::marker_kind::square,
                                                    render::marker_kind::triangle, render::marker_kind::diamond};
    l.marker = kinds[std::size_t(k) % 4];
    l.marker_every = std::max(1, int(n_points / 12));
    l.marker_size_pt = 3.6;
    l.marker_first = (k % 4) * l.marker_every / 4;
}

// Amplitudes across the x axis; the first sample is moved off 0 where the curve needs it.
std::vector<double> amplitudes(const scene& sc, const panel_spec& p) {
    const int n = samples_for(sc, p);
    std::vector<double> a;
    a.reserve(std::size_t(n) + 1);
    for (int i = 0; i <= n; ++i) a.push_back(std::max(p.x.min + (p.x.max - p.x.min) * i / n, 1e-6 * (p.x.max - p.x.min)));
    return a;
}

}  // namespace

void build_period_curves(const scene& sc, const panel_spec& p, render::panel& out) {
    const double T0 = sim::period_small_angle(sc.model.l, sc.model.g);
    const auto amp = amplitudes(sc, p);
    int series = 0;
    if (p.exact) {
        render::line_layer l;
        l.s.series = series++;
        l.legend = "<i>T</i>";
        render::polyline pl;
        for (double a : amp) pl.push_back({a, sim::period_exact(a, sc.model.l, sc.model.g)});
        l.lines.push_back(std::move(pl));
        out.layers.emplace_back(std::move(l));
    }
    for (const auto& name : p.approximations) {
        const auto& ap = find_approximation(name);
        render::line_layer l;
        l.s.series = series++;
        l.legend = legend(name, sc.lang);
        render::polyline pl;
        for (double a : amp) pl.push_back({a, T0 * ap.ratio(a)});
        l.lines.push_back(std::move(pl));
        set_markers(l, p, std::max(0, l.s.series - 1), amp.size());
        out.layers.emplace_back(std::move(l));
    }
}

void build_period_errors(const scene& sc, const panel_spec& p, render::panel& out) {
    const auto amp = amplitudes(sc, p);
    const bool log = p.y.scale == render::axis_scale::log;
    int series = 1;  // series 0 is the exact T in the period figure: keep the same styles
    for (const auto& name : p.approximations) {
        const auto& ap = find_approximation(name);
        render::line_layer l;
        l.s.series = series++;
        l.legend = legend(name, sc.lang);
        render::polyline pl;
        for (double a : amp) {
            const double exact = sim::period_ratio_exact(a);
            const double e = (ap.ratio(a) - exact) / exact;
            // On a log axis the magnitude; zero crossings become gaps, not -infinity.
            pl.push_back({a, log ? (std::fabs(e) > 0 ? std::fabs(e) : std::numeric_limits<double>::quiet_NaN()) : e});
        }
        l.lines.push_back(std::move(pl));
        set_markers(l, p, std::max(0, l.s.series - 1), amp.size());
        out.layers.emplace_back(std::move(l));
    }
}

}  // namespace kyvadlo::scene::detail
