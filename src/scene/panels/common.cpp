#include "scene/panels/common.hpp"

#include "core/error.hpp"
#include "core/quote.hpp"
#include "core/units.hpp"
#include "render/text.hpp"
#include "scene/build_figure.hpp"
#include "scene/localized.hpp"
#include "scene/limits.hpp"
#include "sim/exact_linear.hpp"
#include "sim/models.hpp"
#include "sim/period.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene::panels {

namespace {
key_decl tick_kind_key() { return choice_key("ticks", "auto", {"auto", "pi", "degrees"}, "tick labels: plain numbers, multiples of π, or degrees"); }
key_decl minor_key() { return integer_key("minor", 0, 0, 9, "minor ticks between two major ones (a linear axis)"); }
key_decl tick_labels_key() {
    return {"labels", "string", "", "degrees where step or values are written in deg, pi where written with pi, else auto",
            "auto, pi, degrees", "how the major ticks are labelled"};
}
key_decl ticks_key() {
    key_decl k = with_allowed(tick_kind_key(), "auto, pi, degrees, or a table { step, values, minor, labels }");
    k.type = "string or table";
    k.meaning = "tick labels: plain numbers, multiples of π, or degrees; or a table placing the major ticks";
    k.keys = {
        {"step", "number", "the axis's", "none", "> 0, at most 500 ticks across the range; not on a log axis; \"30deg\", \"pi/4\"",
         "major ticks at the multiples of step"},
        {"values", "array of numbers", "the axis's", "none", "1 to 100 values; [\"0\", \"pi/2\", \"pi\"]; not with step",
         "major ticks at exactly these values"},
        minor_key(),
        tick_labels_key(),
    };
    return k;
}

// Whether the node is a string written with `what` in it ("30deg", "pi/2").
bool written_with(const toml::node& n, std::string_view what) {
    return n.is_string() && n.as_string()->get().find(what) != std::string::npos;
}

// ticks = { step, values, minor, labels } of axis `a` (its range and quantity already read).
void read_tick_rule(const table_reader& axis, axis_spec& a) {
    static const auto keys = key_names(ticks_key().keys);
    const auto t = axis.table("ticks", keys);
    bool deg = false, with_pi = false;
    const auto note = [&](const toml::node& n) {
        deg = deg || written_with(n, "deg");
        with_pi = with_pi || written_with(n, "pi");
    };
    if (t->has("step") && t->has("values")) t->fail("values", "give step or values, not both");
    if (const auto* n = t->node("step")) {
        if (a.scale == render::axis_scale::log) t->fail("step", "a log axis has its ticks at decades; give values = [...] instead");
        a.rule.step = axis_value(*t, *n, "step", a);
        if (!(a.rule.step > 0)) t->fail("step", "expected a step > 0");
        // A fitted range is known only once the curves are: the drawing caps that one.
        if (axis.has("range") && (a.max - a.min) / a.rule.step > 500)
            t->fail("step", fmt::format("{:g} ticks across the range; at most 500 (a larger step)", (a.max - a.min) / a.rule.step));
        note(*n);
    }
    if (const auto* n = t->node("values")) {
        const auto* arr = n->as_array();
        if (!arr || arr->empty() || arr->size() > 100) t->fail("values", "expected an array of 1 to 100 values");
        for (const auto& e : *arr) {
            a.rule.values.push_back(axis_value(*t, e, "values", a));
            if (a.scale == render::axis_scale::log && !(a.rule.values.back() > 0)) t->fail_at(e, "values", "a log axis shows values > 0 only");
            note(e);
        }
    }
    if (!t->has("step") && !t->has("values")) t->fail("ticks", "a ticks table needs step = ... or values = [...]");
    a.rule.minor = int(t->integer(minor_key()));
    if (a.rule.minor > 0 && a.scale == render::axis_scale::log) t->fail("minor", "a log axis draws its own minor ticks (2 to 9 in each decade)");
    const std::string labels = t->choice("labels", deg ? "degrees" : with_pi ? "pi" : "auto", {"auto", "pi", "degrees"});
    a.ticks = labels == "pi" ? render::tick_kind::pi : labels == "degrees" ? render::tick_kind::degrees : render::tick_kind::automatic;
}
key_decl scale_key() { return choice_key("scale", "linear", {"linear", "log"}, "the axis's scale"); }
}  // namespace

double axis_value(const table_reader& t, const toml::node& n, std::string_view key, const axis_spec& a) {
    if (a.q == quantity::plain && !a.unitless_note.empty() && n.is_string()) {
        try {
            return parse_quantity(n.as_string()->get(), quantity::plain);
        } catch (const usage_error&) {
            t.fail_at(n, key, fmt::format("'{}' is not a plain number: {}", quote_input(n.as_string()->get(), 40), a.unitless_note));
        }
    }
    return t.quantity_of(n, key, a.q);
}

std::vector<double> axis_values(const table_reader& t, std::string_view key, const axis_spec& a) {
    const auto* n = t.node(key);
    if (!n) return {};
    const auto* arr = n->as_array();
    if (!arr) return {t.quantity_of(*n, key, a.q)};  // the reader's own message for a non-array
    std::vector<double> out;
    for (const auto& e : *arr) out.push_back(axis_value(t, e, key, a));
    return out;
}

key_decl axis_key(std::string name, std::string quantity, std::string unit, std::string def) {
    key_decl k{std::move(name), "table", "", std::move(def), "",
               "the " + std::string(quantity) + " axis: its range, ticks, label and scale"};
    k.keys = {
        {"range", "[min, max], " + quantity, unit, "per kind (above)", "min < max, each within ±1e12, max - min at least 1e-9 of their size; a log axis needs min > 0", "the axis's range"},
        ticks_key(),
        {"label", "text", "", "per kind (above)", "Pango markup", "the axis label"},
        scale_key(),
    };
    return k;
}

key_decl x_phase_key() { return axis_key("x", "angle", "rad", "range [-3.5, 3.5] rad, label φ"); }
key_decl y_phase_key() {
    return axis_key("y", "angular velocity", "rad/s", "range [-3ω, 3ω] (ω = √(g/l), or √(g/l1)), label v");
}

key_decl legend_key() {
    return choice_key("legend", "none", {"none", "top-left", "top-right", "bottom-left", "bottom-right", "outside-right", "best"},
                      "where the legend is drawn; best: the corner or side inside the plot that covers the fewest texts, then the "
                      "fewest curve samples (the first of top-right, top-left, bottom-left, bottom-right, right, left, bottom, top)");
}

axis_spec default_x(const sim::model&) {
    return {-3.5, 3.5, render::axis_scale::linear, render::tick_kind::automatic, "<i>φ</i>"};
}

axis_spec default_y(const sim::model& m) {
    const double w = m.is_double() ? std::sqrt(m.g / m.l1) : m.omega();
    return {-3 * w, 3 * w, render::axis_scale::linear, render::tick_kind::automatic, "<i>v</i>"};
}

axis_spec period_x() {
    return {0.0, 1.5707963267948966, render::axis_scale::linear, render::tick_kind::degrees, "<i>φ</i><sub>0</sub>"};
}
axis_spec period_y() { return {0.0, 1.0, render::axis_scale::linear, render::tick_kind::automatic, ""}; }

key_decl period_x_key() {
    auto k = axis_key("x", "amplitude", "rad", "range [0, 90°], degree ticks, label φ0");
    k.keys[0].allowed = "0 <= min < max < 180°";
    return k;
}

key_decl approximations_key() {
    return {"approximations", "array of names", "", "[\"T0\", \"lima-arun\", \"bernoulli\"]",
            "the names in numerics.md (kyvadlo period --help), or \"all\"", "which approximations are drawn"};
}

void build_rig(const scene& sc, const rig_options& o, render::panel& out, render::rig_layer::kind which) {
    out.axes_shown = false;
    render::rig_layer r;
    r.which = which;
    r.l1 = sc.model.is_double() ? sc.model.l1 : sc.model.l;
    r.l2 = sc.model.l2;
    r.phi = o.phi;
    r.gamma = o.gamma;
    r.forces = o.forces;
    out.layers.emplace_back(std::move(r));
}

key_decl markers_key() {
    return boolean_key("markers", false, "a different marker shape on each approximation, for black-and-white print");
}

std::vector<std::string> read_approximations(const table_reader& r) {
    std::vector<std::string> shown, names;
    for (const auto& a : sim::period_approximations()) names.emplace_back(a.name);
    if (const auto* n = r.node("approximations")) {
        const auto* arr = n->as_array();
        if (!arr) r.fail("approximations", "expected an array of names");
        for (const auto& e : *arr) {
            if (!e.is_string()) r.fail_at(e, "approximations", "expected a name");
            const std::string a(e.as_string()->get());
            if (a == "all") {
                for (const auto& nm : names) shown.push_back(nm);
                continue;
            }
            if (std::find(names.begin(), names.end(), a) == names.end()) {
                const auto hint = did_you_mean(a, names);
                r.fail_at(e, "approximations", fmt::format("unknown approximation '{}'{}; allowed: all, {}", a,
                                                           hint ? fmt::format(" (did you mean '{}'?)", *hint) : "",
                                                           fmt::join(names, ", ")));
            }
            shown.push_back(a);
        }
        return shown;
    }
    return {"T0", "lima-arun", "bernoulli"};
}

key_decl tol_key() {
    return number_key("tol", "number", quantity::plain, 1e-8, 1e-14, 1e-3,
                      "the integration's absolute tolerance a step (dop853); flips and section crossings are then found on the step's dense output, as closely as a double resolves");
}

double read_chaos_tol(const table_reader& r, const sim::model& m) {
    if (!m.is_double()) r.fail("kind", "chaos panels need the double model");
    return r.quantity(tol_key());
}

key_decl bob_colors_key() {
    return {"bob_colors", "array of colours", "", "each bob its trail's colour", "\"#rrggbb\" or \"#rrggbbaa\"; not with fan",
            "the bobs' colours, cycled: one a pendulum, or upper and lower of each double pendulum; the trails take them too"};
}

void read_bob_colors(const table_reader& r, motion_options& p) {
    const auto* n = r.node("bob_colors");
    if (!n) return;
    const auto* arr = n->as_array();
    if (!arr || arr->empty()) r.fail("bob_colors", "expected a non-empty array of colours \"#rrggbb\" or \"#rrggbbaa\"");
    if (p.fan_count > 0) r.fail("bob_colors", "a fan is coloured by the colour map, by index; remove bob_colors or fan");
    for (const auto& e : *arr) {
        render::color c;
        if (!e.is_string() || !render::parse_color(e.as_string()->get(), c))
            r.fail_at(e, "bob_colors", "expected a colour \"#rrggbb\" or \"#rrggbbaa\"");
        p.bob_colors.push_back(c);
    }
}

key_decl trail_key() { return number_key("trail", "time", quantity::time, 1.0, 0, 60, "the length of the fading trail"); }
key_decl trail_width_key() {
    return number_key("trail_width", "length", quantity::page_length, "0.25 % of the frame's height, at least 1.2 line widths (a phase point's 1.6; a fan's 0.5 line widths)",
                      0.1, 100, "the trail's width (pt: a pixel of the frame)");
}

key_decl panel_model_key() {
    // Read only when given: its default is the scene's model, not one of the choices.
    auto k = choice_key("model", "simple", {"linear", "linear-damped", "simple", "damped"}, "this panel's model instead of the scene's");
    k.def = std::string("the scene's");
    k.value->choice_def.clear();
    return k;
}

key_decl sweep_key(std::string def, std::string allowed, std::string meaning) {
    return {"sweep", "[from, to] of angles", "rad", std::move(def), std::move(allowed), std::move(meaning)};
}

double x_axis_pixels_per_radian(const panel_spec& p, const panel_options&, double w, double) { return w / (p.x.max - p.x.min); }
double bob_pixels_per_radian(const panel_spec&, const panel_options&, double w, double h) { return std::min(w, h) / 2.24; }

double motion_steps(const scene& sc, const panel_spec&, const motion_options& p) {
    // Simulation seconds: a slowed video integrates less, a sped-up one more.
    const double seconds = sim_time(sc.video.clock, double(sc.video.frames) * sc.video.fps_den / sc.video.fps_num);
    const double motions = double(p.motions.size()) + p.cloud_count + p.fan_count;
    double fastest = std::max(std::fabs(p.cloud[2]), std::fabs(p.cloud[3]));
    for (const auto& s : p.motions) fastest = std::max({fastest, std::fabs(s[1]), std::fabs(s[3])});
    return integration_work(sc, fastest, motions, seconds, 1e-10);
}

// The parser checked the names.
const sim::period_approximation& find_approximation(const std::string& name) {
    for (const auto& a : sim::period_approximations())
        if (a.name == name) return a;
    return sim::period_approximations().front();  // names were validated by the parser
}

// Legend text of an approximation in the scene's language.
std::string approximation_legend(const std::string& name, const std::string& lang) {
    static const std::map<std::string, localized> text{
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
    return it->second(lang);
}

// Amplitudes across the x axis; the first sample is moved off 0 where the curve needs it.
std::vector<double> amplitudes(const scene& sc, const panel_spec& p) {
    const int n = detail::samples_for(sc, p);
    std::vector<double> a;
    a.reserve(std::size_t(n) + 1);
    for (int i = 0; i <= n; ++i) a.push_back(std::max(p.x.min + (p.x.max - p.x.min) * i / n, 1e-6 * (p.x.max - p.x.min)));
    return a;
}

// The style's highlight, solid.
render::stroke highlight(const scene& sc) {
    render::stroke s;
    s.c = sc.style.highlight;
    s.width_pt = sc.style.highlight_width_pt;
    s.dash_pt = std::vector<double>{};
    return s;
}

render::stroke solid(int series) {
    render::stroke s;
    s.series = series;
    s.dash_pt = std::vector<double>{};
    return s;
}

// The model's vector field (phi', v') at a point of the phase plane, from the same equations
// that are integrated.
void mark_moving(render::panel& out, std::size_t first) {
    for (std::size_t i = first; i < out.layers.size(); ++i) out.layers[i].moving = true;
}

render::oscillator_field vector_field(const sim::model& m) {
    const bool linear = m.kind == sim::model_kind::linear || m.kind == sim::model_kind::linear_damped;
    const auto rhs = sim::make_pendulum_rhs(m);  // the same w^2 and c as make_linear_rhs
    return {rhs.w2, rhs.c, linear};
}

render::grid2d energy_grid(const sim::model& m, const panel_spec& p, int nx, int ny) {
    render::grid2d g;
    g.nx = nx;
    g.ny = ny;
    g.x0 = p.x.min;
    g.x1 = p.x.max;
    g.y0 = p.y.min;
    g.y1 = p.y.max;
    g.values.reserve(std::size_t(nx) * std::size_t(ny));
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            g.values.push_back(sim::energy(m, {g.x0 + (g.x1 - g.x0) * i / (nx - 1), g.y0 + (g.y1 - g.y0) * j / (ny - 1), 0, 0}));
    return g;
}

std::vector<render::polyline> separatrix_curves(double w, double x_min, double x_max, int n) {
    std::vector<render::polyline> lines;
    for (double sign : {1.0, -1.0}) {
        render::polyline pl;
        for (int i = 0; i <= n; ++i) {
            const double phi = x_min + (x_max - x_min) * i / n;
            pl.push_back({phi, sign * 2 * w * std::fabs(std::cos(0.5 * phi))});
        }
        lines.push_back(std::move(pl));
    }
    return lines;
}

bool hugs_separatrix(double h, double w, double pt_x, double pt_v, double gap_pt) {
    if (!(h + w * w >= 0)) return false;  // below the bottom of the well: no curve
    // At φ = 0 the curves lie √(2(h + ω²)) and 2ω high; towards the saddle the vertical gap grows
    // as 1/cos(φ/2) while the separatrix tilts, and the page distance across is least where
    // cos²(φ/2) = (1 + k²)/(2k²) with k = ω pt_v / pt_x the slope's page scale (when k > 1):
    // 2k/(1 + k²) of the gap at φ = 0.
    const double at_top = std::fabs(std::sqrt(2 * (h + w * w)) - 2 * w) * pt_v;
    const double k = w * pt_v / pt_x;
    return at_top * (k > 1 ? 2 * k / (1 + k * k) : 1.0) < gap_pt;
}

void check_markup_at(const table_reader& r, std::string_view key, const std::string& markup) {
    try {
        render::check_markup(markup);
    } catch (const usage_error& e) {
        r.fail(key, e.what());
    }
}

axis_spec read_axis(const table_reader& panel, std::string_view key, quantity q, axis_spec def) {
    static const auto keys = key_names(axis_key("x", "", "", "").keys);
    auto t = panel.table(key, keys);
    def.q = q;
    if (!t) return def;
    axis_spec a = def;
    if (t->has("range")) {
        const auto r = axis_values(*t, "range", a);
        // Ticks and mapping need a finite span that a double resolves.
        if (r.size() != 2 || !(r[1] > r[0]) || !(std::fabs(r[0]) <= 1e12 && std::fabs(r[1]) <= 1e12) ||
            !(r[1] - r[0] >= 1e-9 * std::max({1e-300, std::fabs(r[0]), std::fabs(r[1])})))
            t->fail("range", "expected [min, max] with min < max, each within ±1e12 and max - min at least 1e-9 of their size");
        a.min = r[0];
        a.max = r[1];
    }
    a.scale = t->choice(scale_key()) == "log" ? render::axis_scale::log : render::axis_scale::linear;
    if (a.scale == render::axis_scale::log && !(a.min > 0)) t->fail("range", "a log axis needs min > 0");
    if (const auto* n = t->node("ticks"); n && n->is_table()) {
        read_tick_rule(*t, a);
    } else {
        const std::string ticks = t->choice(tick_kind_key());
        a.ticks = ticks == "pi" ? render::tick_kind::pi : ticks == "degrees" ? render::tick_kind::degrees : render::tick_kind::automatic;
    }
    if (t->has("label")) a.unit.clear();  // the scene's label is kept as written
    a.label = t->text("label", a.label);
    check_markup_at(*t, "label", a.label);
    return a;
}

render::panel::legend_pos read_legend(const table_reader& r) {
    const std::string v = r.choice(legend_key());
    using lp = render::panel::legend_pos;
    if (v == "top-left") return lp::top_left;
    if (v == "top-right") return lp::top_right;
    if (v == "bottom-left") return lp::bottom_left;
    if (v == "bottom-right") return lp::bottom_right;
    if (v == "outside-right") return lp::outside_right;
    if (v == "best") return lp::best;
    return lp::none;
}

std::array<double, 2> read_sweep(const table_reader& r) {
    const auto sw = r.quantities("sweep", quantity::angle);
    if (sw.size() != 2 || !(sw[0] > 0 && sw[1] > sw[0] && sw[1] < 3.14159265358979))
        r.fail("sweep", "expected [from, to] amplitudes with 0 < from < to < 180 deg");
    return {sw[0], sw[1]};
}

std::vector<std::array<double, 4>> read_motions(const table_reader& r, bool two, bool generated) {
    std::vector<std::array<double, 4>> motions;
    const auto* n = r.node("starts");
    if (!generated && (!n || !n->as_array() || n->as_array()->empty()))
        r.fail("starts", two ? "expected [[phi0, dphi0, gamma0, dgamma0], ...]" : "expected [[phi0, dphi0], ...]");
    if (n && n->as_array()) for (const auto& e : *n->as_array()) {
        const auto* arr = e.as_array();
        const std::size_t want = two ? 4 : 2;
        if (!arr || arr->size() != want)
            r.fail_at(e, "starts", two ? "expected [phi0, dphi0, gamma0, dgamma0]" : "expected [phi0, dphi0]");
        std::array<double, 4> st{0, 0, 0, 0};
        for (std::size_t k = 0; k < want; ++k)
            st[k] = r.quantity_of(*arr->get(k), "starts", k % 2 == 0 ? quantity::angle : quantity::angular_velocity);
        motions.push_back(st);
    }
    return motions;
}

void warn_starts_off_axes(const table_reader& r, panel_spec& p) {
    const auto* n = r.node("starts");
    if (!n || !n->as_array()) return;
    const double deg = std::numbers::pi / 180;
    const auto inside = [](double v, const axis_spec& a) { return v >= a.min && v <= a.max; };
    for (const auto& e : *n->as_array()) {
        const auto* pair = e.as_array();
        if (!pair || pair->size() < 2) continue;
        const toml::node &a = *pair->get(0), &b = *pair->get(1);
        const double phi = r.quantity_of(a, "starts", quantity::angle), v = r.quantity_of(b, "starts", quantity::angular_velocity);
        if (inside(phi, p.x) && inside(v, p.y)) continue;
        const auto text = [](const toml::node& x) {
            if (const auto* s = x.as_string()) return fmt::format("\"{}\"", s->get());
            return fmt::format("{:g}", x.is_integer() ? double(x.as_integer()->get()) : x.as_floating_point()->get());
        };
        // Only a bare number can have been meant in degrees; the hint is given where that reading fits.
        std::string hint;
        const bool bare_phi = !a.is_string(), bare_v = !b.is_string();
        const double phi_deg = bare_phi ? phi * deg : phi, v_deg = bare_v ? v * deg : v;
        const bool phi_off = !inside(phi, p.x), v_off = !inside(v, p.y);
        if ((!phi_off || (bare_phi && inside(phi_deg, p.x))) && (!v_off || (bare_v && inside(v_deg, p.y)))) {
            std::vector<std::string> s;
            if (phi_off) s.push_back(fmt::format("{:g}deg", phi));
            if (v_off) s.push_back(fmt::format("{:g}deg/s", v));
            hint = fmt::format("; did you mean {}?", fmt::join(s, " and "));
        }
        p.warnings.push_back(fmt::format("{}: {}: starts: the start [{}, {}] lies outside the axes (φ from {:.4g} to {:.4g} rad, v from {:.4g} to {:.4g} rad/s); "
                                         "a bare number is rad or rad/s{}",
                                         location_of(r.file(), e).str(), r.context(), text(a), text(b), p.x.min, p.x.max, p.y.min,
                                         p.y.max, hint));
    }
}

void warn_bare_turns(const table_reader& r, const toml::node& angle, std::string_view key, std::vector<std::string>& warnings) {
    if (angle.is_string() || !(angle.is_integer() || angle.is_floating_point())) return;
    const double v = angle.is_integer() ? double(angle.as_integer()->get()) : angle.as_floating_point()->get();
    if (!(std::fabs(v) > 2 * std::numbers::pi)) return;
    warnings.push_back(fmt::format("{}: {}: {}: the angle {:g} is a bare number, so {:g} rad ({:.3g} turns); did you mean \"{:g}deg\"?",
                                   location_of(r.file(), angle).str(), r.context(), key, v, v, std::fabs(v) / (2 * std::numbers::pi), v));
}

std::optional<sim::model_kind> read_panel_model(const table_reader& r, const sim::model& m) {
    if (!r.has("model")) return std::nullopt;
    const auto kind = sim::parse_model_kind(r.choice(panel_model_key()));
    if (m.is_double()) r.fail("model", "a single-pendulum model, with a single-pendulum scene model");
    return kind;
}

}  // namespace kyvadlo::scene::panels
