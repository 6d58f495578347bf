#include "scene/panels/spectrum.hpp"

#include "render/ticks.hpp"
#include "scene/limits.hpp"
#include "scene/localized.hpp"
#include "scene/panels/common.hpp"
#include "scene/panels/curve_style.hpp"
#include "sim/simulate.hpp"
#include "sim/spectrum.hpp"
#include "sim/spectrum_peaks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::scene::panels {

namespace {
constexpr double two_pi = 2 * std::numbers::pi;

// The panel's model: the scene's, or its kind replaced by the panel's `model`.
sim::model model_of(const scene& sc, const spectrum_options& own) {
    sim::model m = sc.model;
    if (own.model_kind) m.kind = *own.model_kind;
    return m;
}
// Closed forms: the simple pendulum's nome series, the linear one's single line; the rest by FFT.
bool exact(const sim::model& m) { return m.kind == sim::model_kind::simple || m.kind == sim::model_kind::linear; }
// The FFT's samples: a power of two, the Nyquist frequency at least twice the x axis's end.
std::size_t fft_samples(const panel_spec& p, const spectrum_options& own) { return sim::fft_sample_count(own.duration, p.x.max); }

key_decl duration_key() {
    return with_allowed(number_key("duration", "time", quantity::time, "40 · 2π/ω", 1e-3, 1e6,
                                   "the span of φ(t) the FFT analyses; its resolution is 1/duration"),
                        "1e-3 to 1e6 s; only for the FFT (damped and double models)");
}

void parse(const table_reader& r, panel_spec& p, spectrum_options& own, const sim::model& scene_model) {
    own.model_kind = read_panel_model(r, scene_model);
    sim::model m = scene_model;
    if (own.model_kind) m.kind = *own.model_kind;
    p.x = read_axis(r, "x", quantity::plain, {0, sim::spectrum_default_top_hz(m), render::axis_scale::linear, render::tick_kind::automatic, "<i>f</i>", "Hz"});
    p.y = read_axis(r, "y", quantity::angle,
                    {1e-8, 10, render::axis_scale::log, render::tick_kind::automatic, localized{"amplituda", "amplitude"}(r.lang()), "rad"});
    if (p.x.min < 0) r.fail("x", "frequencies start at 0 Hz or above");
    if (p.y.scale == render::axis_scale::linear && p.y.min > 0) r.fail("y", "a linear amplitude axis starts at 0 or below");
    own.starts = read_motions(r, m.is_double(), false);
    if (own.starts.size() > 12) r.fail("starts", fmt::format("{} starts; at most 12", own.starts.size()));
    for (const auto& s : own.starts) {
        if (s[0] == 0 && s[1] == 0 && s[2] == 0 && s[3] == 0) r.fail("starts", "a start at rest has no spectrum");
        if (m.kind == sim::model_kind::simple && sim::simple_period(m.g / m.l, s[0], s[1]) == 0)
            r.fail("starts", fmt::format("[{:g}, {:g}] lies on the separatrix: the motion has no period and no harmonics", s[0], s[1]));
    }
    own.duration = r.quantity(duration_key(), sim::spectrum_default_duration(m));
    if (exact(m) && r.has("duration")) r.fail("duration", "the simple and linear models' harmonics are exact; duration is for the FFT of other models");
    if (const auto* n = r.node("linear"); n && n->as_table()) {
        static const auto keys = key_names(curve_style_keys());
        const auto look = read_curve_style(*r.table("linear", keys));
        own.linear_stroke = stroke_of(look, 0);
        own.linear_label = look.label;
        own.linear_line = true;
    } else {
        own.linear_line = r.boolean("linear", !m.is_double());
    }
    if (own.linear_line && m.is_double()) r.fail("linear", "the double pendulum has two normal modes, not one linear line; set linear = false");
}

// A start's legend: its angle in degrees, and its speed where it has one.
std::string start_legend(const std::array<double, 4>& s, char decimal) {
    const double deg = std::round(s[0] * 180 / std::numbers::pi * 10) / 10;
    std::string t = fmt::format("<i>φ</i><sub>0</sub> = {}°", render::figure_number(fmt::format("{:g}", deg), decimal));
    if (s[1] != 0) t += fmt::format(", <i>v</i><sub>0</sub> = {} rad/s", render::figure_number(fmt::format("{:g}", s[1]), decimal));
    return t;
}

// The marker of start i: a different shape each, for black-and-white print.
render::marker_kind marker_of(std::size_t i) {
    static constexpr render::marker_kind k[] = {render::marker_kind::circle, render::marker_kind::square,
                                                 render::marker_kind::triangle, render::marker_kind::diamond};
    return k[i % 4];
}

void build(const scene& sc, const panel_spec& p, const spectrum_options& own, render::panel& out, render::figure& fig) {
    const sim::model m = model_of(sc, own);
    const bool log = p.y.scale == render::axis_scale::log;
    const double floor = log ? p.y.min : 0.0;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (own.linear_line) {
        // The linear model's one line at w / 2 pi, of amplitude sqrt(phi0^2 + (v0/w)^2) for each start.
        render::line_layer l;
        l.s = own.linear_stroke;
        if (!l.s.c) l.s.c = render::color{0.45, 0.45, 0.45, 1};
        if (!l.s.dash_pt) l.s.dash_pt = std::vector<double>{5, 2.5};
        l.legend = !own.linear_label.empty() ? own.linear_label : localized{"lineární model", "linear model"}(sc.lang);
        const double w = std::sqrt(m.g / m.l), f = w / two_pi;
        for (const auto& s : own.starts) l.lines.push_back({{f, floor}, {f, std::hypot(s[0], s[1] / w)}});
        l.marker = render::marker_kind::diamond;
        l.marker_first = 1;
        l.marker_every = 2;
        out.layers.emplace_back(std::move(l));
    }
    if (exact(m)) {
        const double w2 = m.g / m.l;
        for (std::size_t i = 0; i < own.starts.size(); ++i) {
            const auto& s = own.starts[i];
            std::vector<sim::spectral_line> lines;
            if (m.kind == sim::model_kind::linear) {
                lines.push_back({1, std::sqrt(w2) / two_pi, std::hypot(s[0], s[1] / std::sqrt(w2))});
            } else {
                const double T = sim::simple_period(w2, s[0], s[1]);
                lines = sim::simple_harmonics(w2, s[0], s[1], int(std::min(1e5, std::floor(p.x.max * T)) + 1));
            }
            // Stems from the axis's foot to each harmonic inside the plot, a marker on each top.
            render::line_layer stems, tops;
            stems.s.series = tops.s.series = int(i);
            stems.s.dash_pt = std::vector<double>{};
            tops.line = false;
            tops.marker = marker_of(i);
            tops.legend = start_legend(s, render::decimal_of(sc.style));
            render::polyline top_points;
            for (const auto& l : lines) {
                if (l.hz < p.x.min || l.hz > p.x.max || (log && l.amplitude < p.y.min)) continue;
                stems.lines.push_back({{l.hz, floor}, {l.hz, std::min(l.amplitude, p.y.max)}});
                if (l.amplitude <= p.y.max) top_points.push_back({l.hz, l.amplitude});
            }
            tops.lines.push_back(std::move(top_points));
            out.layers.emplace_back(std::move(stems));
            out.layers.emplace_back(std::move(tops));
        }
        return;
    }
    // No period: a Hann-windowed FFT of the integrated angle over the panel's duration.
    const std::size_t n = fft_samples(p, own);
    std::vector<double> times(n);
    for (std::size_t j = 0; j < n; ++j) times[j] = own.duration * double(j) / double(n);
    sim::integrate_options o;
    o.estimate_error = false;
    o.tol = 1e-10;
    for (std::size_t i = 0; i < own.starts.size(); ++i) {
        const auto& s = own.starts[i];
        const auto tr = sim::simulate(m, {s[0], s[1], s[2], s[3]}, times, o);
        std::vector<double> phi(n);
        for (std::size_t j = 0; j < n; ++j) phi[j] = tr.x[j][0];
        const auto amp = sim::hann_amplitudes(phi);
        render::line_layer l;
        l.s.series = int(i);
        l.s.dash_pt = std::vector<double>{};
        l.legend = start_legend(s, render::decimal_of(sc.style));
        render::polyline pl;
        for (std::size_t k = 0; k < amp.size(); ++k) {
            const double f = double(k) / own.duration;
            if (f < p.x.min) continue;
            if (f > p.x.max) break;
            pl.push_back({f, log && !(amp[k] > 0) ? nan : amp[k]});
        }
        l.lines.push_back(std::move(pl));
        out.layers.emplace_back(std::move(l));
    }
    fig.notes.push_back(fmt::format("spectrum: FFT of {:g} s of phi(t) in {} samples under a Hann window, resolution {:.4g} Hz",
                                    own.duration, n, 1 / own.duration));
}

double steps(const scene& sc, const panel_spec&, const spectrum_options& own) {
    if (exact(model_of(sc, own))) return 0;
    double fastest = 0;
    for (const auto& s : own.starts) fastest = std::max({fastest, std::fabs(s[1]), std::fabs(s[3])});
    return integration_work(sc, fastest, double(own.starts.size()), own.duration, 1e-10);
}
}  // namespace

const panel_unit& spectrum_unit() {
    auto linear = key_decl{"linear", "boolean or table", "", "true (false for the double model)",
                           "true, false, or a table of the keys below", "the linear model's single line at ω/2π, dashed grey unless its table says"};
    linear.keys = curve_style_keys();
    static const panel_unit u = make_unit(kind<spectrum_options>{
        .axes = true,
        .decl = {"spectrum",
         "The amplitudes of the harmonics of φ(t) for given starts against the frequency in Hz: exact stems from the "
         "closed form's nome series for the simple and linear models, a Hann-windowed FFT of the integrated motion for the "
         "damped and double ones.",
         {axis_key("x", "frequency", "Hz", "range [0, 6 ω/2π], label f (Hz)"),
          axis_key("y", "amplitude", "rad", "range [1e-8, 10] rad, log scale, label amplitude (rad)"),
          {"starts", "array of [φ0, v0] (double model: [φ0, v0, γ0, w0])", "rad, rad/s", "required", "1 to 12 starts, not at rest nor on the separatrix",
           "the motions whose spectra are drawn"},
          panel_model_key(),
          duration_key(),
          linear},
         "[[panel]]\nkind = \"spectrum\"\nstarts = [[\"30deg\", 0], [\"120deg\", 0], [\"170deg\", 0]]\n"
         "x = { range = [0, 4] }\ny = { range = [1e-10, 10], scale = \"log\" }\nlinear = { dash = \"dashed\", label = \"linear\", color = \"grey\", width = 0.8 }\n"
         "legend = \"top-right\"\n",
         "../tests/references/spectrum.png"},
        .parse = parse, .build = build, .steps = steps});
    return u;
}

}  // namespace kyvadlo::scene::panels
