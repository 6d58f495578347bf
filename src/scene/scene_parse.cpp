// Scene files: [scene], [model], [style], [[panel]]; see scenes/thesis/*.toml.
#include "scene/panel_values.hpp"
#include "scene/scene.hpp"
#include "scene/style_reader.hpp"
#include "scene/toml_reader.hpp"
#include "sim/period.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace kyvadlo::scene {

namespace {

struct kind_info {
    panel_kind kind;
    std::vector<std::string> keys;  // beyond the common ones
    quantity x_quantity, y_quantity;
};

const std::map<std::string, kind_info>& kinds() {
    static const std::map<std::string, kind_info> k{
        {"rig-simple", {panel_kind::rig_simple, {"phi", "forces"}, quantity::angle, quantity::angle}},
        {"rig-double", {panel_kind::rig_double, {"phi", "gamma"}, quantity::angle, quantity::angle}},
        {"phase-portrait", {panel_kind::phase_portrait,
                            {"x", "y", "curves", "levels", "level_count", "starts", "duration", "separatrix", "arrows", "legend",
                             "field", "heatmap", "heatmap_label", "level_labels"},
                            quantity::angle, quantity::angular_velocity}},
        {"linearized-portrait", {panel_kind::linearized_portrait, {"x", "y", "arrows"}, quantity::angle, quantity::angular_velocity}},
        {"period-curves", {panel_kind::period_curves, {"x", "y", "approximations", "exact", "legend", "markers"}, quantity::angle, quantity::time}},
        {"period-errors", {panel_kind::period_errors, {"x", "y", "approximations", "legend", "markers"}, quantity::angle, quantity::plain}},
        {"energy-surface", {panel_kind::energy_surface, {"x", "y", "z", "z_label", "plane_label", "azimuth", "elevation"},
                            quantity::angle, quantity::angular_velocity}},
        {"mode-shape", {panel_kind::mode_shape, {"mode", "phi", "period_label"}, quantity::angle, quantity::angle}},
        {"flip-map", {panel_kind::flip_map, {"x", "y", "size", "t_max", "tol"}, quantity::angle, quantity::angle}},
        {"poincare", {panel_kind::poincare, {"x", "y", "energy", "count", "duration", "tol"}, quantity::angle, quantity::angular_velocity}},
        {"lyapunov-energy", {panel_kind::lyapunov_energy, {"x", "y", "energies", "count", "duration", "tol"}, quantity::plain, quantity::plain}},
        {"lyapunov-convergence", {panel_kind::lyapunov_convergence, {"x", "y", "phi", "gamma", "duration", "tol", "legend"}, quantity::time, quantity::plain}},
        {"pendulum", {panel_kind::pendulum_motion, {"starts", "trail", "model", "sweep"}, quantity::length, quantity::length}},
        {"period-trace", {panel_kind::period_trace, {"x", "y", "approximations", "sweep", "legend"}, quantity::angle, quantity::plain}},
        {"phase-point", {panel_kind::phase_point, {"x", "y", "starts", "trail", "separatrix", "model", "cloud"}, quantity::angle, quantity::angular_velocity}},
        {"double-pendulum", {panel_kind::double_motion, {"starts", "trail", "fan", "mode"}, quantity::length, quantity::length}},
    };
    return k;
}

std::vector<std::string> kind_names() {
    std::vector<std::string> n;
    for (const auto& [name, _] : kinds()) n.push_back(name);
    return n;
}

panel_spec read_panel(const toml::table& t, const std::string& file, int index, const std::string& lang, const sim::model& m) {
    const std::string context = fmt::format("[[panel]] {}", index);
    const std::vector<std::string> common{"kind", "position", "title"};
    // The kind decides the other keys, so read it before checking them.
    const auto* kn = t.get("kind");
    if (!kn || !kn->is_string())
        throw usage_error(fmt::format("{}: {}: kind: missing or not a string; allowed: {}",
                                      (kn ? location_of(file, *kn) : location_of(file, t)).str(), context,
                                      fmt::join(kind_names(), ", ")));
    const std::string kind(kn->as_string()->get());
    const auto it = kinds().find(kind);
    if (it == kinds().end()) {
        const auto hint = did_you_mean(kind, kind_names());
        throw usage_error(fmt::format("{}: {}: kind: '{}' is not a panel kind{}; allowed: {}", location_of(file, *kn).str(),
                                      context, kind, hint ? fmt::format(" (did you mean '{}'?)", *hint) : "",
                                      fmt::join(kind_names(), ", ")));
    }
    std::vector<std::string> keys = common;
    keys.insert(keys.end(), it->second.keys.begin(), it->second.keys.end());
    const table_reader r(t, file, context, keys, lang);

    panel_spec p;
    p.kind = it->second.kind;
    p.loc = location_of(file, t);
    if (r.has("position")) {
        const auto pos = r.quantities("position", quantity::plain);
        if (pos.size() != 4 || pos[0] < 0 || pos[1] < 0 || pos[2] <= 0 || pos[3] <= 0 || pos[0] + pos[2] > 1.0001 || pos[1] + pos[3] > 1.0001)
            r.fail("position", "expected [left, top, width, height] as fractions of the figure, inside [0, 1]");
        p.position = {pos[0], pos[1], pos[2], pos[3]};
    }
    p.title = r.text("title", "");
    check_markup_at(r, "title", p.title);
    const double w = m.is_double() ? std::sqrt(m.g / m.l1) : m.omega();
    axis_spec dx{-3.5, 3.5, render::axis_scale::linear, render::tick_kind::automatic, "<i>φ</i>"};
    axis_spec dy{-3 * w, 3 * w, render::axis_scale::linear, render::tick_kind::automatic, "<i>v</i>"};
    if (p.kind == panel_kind::period_curves || p.kind == panel_kind::period_errors) {
        dx = {0.0, 1.5707963267948966, render::axis_scale::linear, render::tick_kind::degrees, "<i>φ</i><sub>0</sub>"};
        dy = {0.0, 1.0, render::axis_scale::linear, render::tick_kind::automatic, ""};
    }
    p.x = read_axis(r, "x", it->second.x_quantity, dx);
    p.y = read_axis(r, "y", it->second.y_quantity, dy);
    if (r.has("legend")) p.legend = read_legend(r);

    switch (p.kind) {
    case panel_kind::rig_simple:
        p.phi = r.quantity("phi", quantity::angle, 0.55, -3.2, 3.2);
        p.forces = r.boolean("forces", true);
        break;
    case panel_kind::rig_double:
        p.phi = r.quantity("phi", quantity::angle, 0.5, -3.2, 3.2);
        p.gamma = r.quantity("gamma", quantity::angle, 0.9, -3.2, 3.2);
        break;
    case panel_kind::phase_portrait: {
        p.trajectories = r.choice("curves", "levels", {"levels", "trajectories"}) == "trajectories";
        p.levels = r.quantities("levels", quantity::plain);
        p.level_count = int(r.integer("level_count", 12, 1, 500));
        if (p.levels.size() > 500) r.fail("levels", fmt::format("{} levels; at most 500", p.levels.size()));
        if (const auto* n = r.node("starts")) {
            const auto* arr = n->as_array();
            if (!arr) r.fail("starts", "expected an array of [phi0, dphi0] pairs");
            for (const auto& e : *arr) {
                const auto* pair = e.as_array();
                if (!pair || pair->size() != 2) r.fail_at(e, "starts", "expected [phi0, dphi0], e.g. [\"30deg\", 0]");
                p.starts.push_back({r.quantity_of(*pair->get(0), "starts", quantity::angle),
                                    r.quantity_of(*pair->get(1), "starts", quantity::angular_velocity)});
            }
        }
        if (p.starts.size() > 1000) r.fail("starts", fmt::format("{} trajectories; at most 1000", p.starts.size()));
        if (p.trajectories && p.starts.empty()) r.fail("starts", "curves = \"trajectories\" needs starts = [[phi0, dphi0], ...]");
        p.duration = r.quantity("duration", quantity::time, 10.0, 1e-6, 1e6);
        p.separatrix = r.boolean("separatrix", false);
        if (p.separatrix && m.kind != sim::model_kind::simple) r.fail("separatrix", "the separatrix exists for the simple model only");
        p.arrows = int(r.integer("arrows", 0, 0, 20));
        p.field = r.choice("field", "none", {"none", "quiver", "streamlines"});
        p.heatmap = r.boolean("heatmap", false);
        p.heatmap_label = r.text("heatmap_label", "<i>H</i>");
        check_markup_at(r, "heatmap_label", p.heatmap_label);
        p.level_labels = r.boolean("level_labels", false);
        if (p.level_labels && p.trajectories) r.fail("level_labels", "level labels need curves = \"levels\"");
        if (m.is_double()) r.fail("kind", "a phase portrait needs a single-pendulum model");
        break;
    }
    case panel_kind::linearized_portrait:
        p.arrows = int(r.integer("arrows", 1, 0, 20));
        if (m.kind != sim::model_kind::simple && m.kind != sim::model_kind::damped)
            r.fail("kind", "the linearised portrait is drawn for the simple or damped model");
        break;
    case panel_kind::period_curves:
    case panel_kind::period_errors: {
        std::vector<std::string> names;
        for (const auto& a : sim::period_approximations()) names.emplace_back(a.name);
        if (const auto* n = r.node("approximations")) {
            const auto* arr = n->as_array();
            if (!arr) r.fail("approximations", "expected an array of names");
            for (const auto& e : *arr) {
                if (!e.is_string()) r.fail_at(e, "approximations", "expected a name");
                const std::string a(e.as_string()->get());
                if (a == "all") {
                    for (const auto& nm : names) p.approximations.push_back(nm);
                    continue;
                }
                if (std::find(names.begin(), names.end(), a) == names.end()) {
                    const auto hint = did_you_mean(a, names);
                    r.fail_at(e, "approximations", fmt::format("unknown approximation '{}'{}; allowed: all, {}", a,
                                                               hint ? fmt::format(" (did you mean '{}'?)", *hint) : "",
                                                               fmt::join(names, ", ")));
                }
                p.approximations.push_back(a);
            }
        } else {
            p.approximations = {"T0", "lima-arun", "bernoulli"};
        }
        p.exact = p.kind == panel_kind::period_curves ? r.boolean("exact", true) : false;
        p.markers = r.boolean("markers", false);
        if (p.x.max >= 3.14159265358979) r.fail("x", "amplitudes must stay below 180 deg");
        if (p.x.min < 0) r.fail("x", "amplitudes must be >= 0");
        if (m.kind != sim::model_kind::simple) r.fail("kind", "period panels need the simple model");
        break;
    }
    case panel_kind::energy_surface: {
        const auto z = r.quantities("z", quantity::plain);
        if (!z.empty() && (z.size() != 2 || !(z[1] > z[0]) || !(std::fabs(z[0]) <= 1e12 && std::fabs(z[1]) <= 1e12)))
            r.fail("z", "expected [min, max] with min < max, each within ±1e12");
        p.z_min = z.empty() ? -m.omega() * m.omega() : z[0];
        p.z_max = z.empty() ? 3 * m.omega() * m.omega() : z[1];
        p.z_label = r.text("z_label", "<i>H</i>(<i>φ</i>, <i>v</i>)");
        p.plane_label = r.text("plane_label", "<i>h</i> = <i>ω</i><sup>2</sup>");
        check_markup_at(r, "z_label", p.z_label);
        check_markup_at(r, "plane_label", p.plane_label);
        p.azimuth = r.quantity("azimuth", quantity::plain, -37.5, -360, 360);
        p.elevation = r.quantity("elevation", quantity::plain, 30, 0, 90);
        if (m.kind != sim::model_kind::simple) r.fail("kind", "the energy surface is drawn for the simple model");
        break;
    }
    case panel_kind::flip_map:
    case panel_kind::poincare:
    case panel_kind::lyapunov_energy:
    case panel_kind::lyapunov_convergence: {
        if (!m.is_double()) r.fail("kind", "chaos panels need the double model");
        p.tol = r.quantity("tol", quantity::plain, 1e-8, 1e-14, 1e-3);
        p.duration = r.quantity("duration", quantity::time, p.kind == panel_kind::poincare ? 300.0 : 60.0, 1e-3, 1e6);
        p.count = int(r.integer("count", p.kind == panel_kind::poincare ? 12 : 24, 1, 1000));
        p.size = int(r.integer("size", 120, 2, 4000));
        p.t_max = r.quantity("t_max", quantity::time, 0.0, 0.0, 1e6);
        if (p.t_max == 0) p.t_max = 100 * std::sqrt(m.l1 / m.g);  // not given (or 0): 100 time units
        p.energy = r.quantity("energy", quantity::plain, 0.0, -1e12, 1e12);
        p.energies = r.quantities("energies", quantity::plain);
        if (p.kind == panel_kind::lyapunov_energy &&
            (p.energies.size() != 2 || !(p.energies[1] > p.energies[0]) || !(std::fabs(p.energies[0]) <= 1e12 && std::fabs(p.energies[1]) <= 1e12)))
            r.fail("energies", "expected [min, max] energies in J, min < max, each within ±1e12");
        if (p.kind == panel_kind::poincare && !r.has("energy")) r.fail("energy", "a Poincare section needs the energy (J)");
        p.phi = r.quantity("phi", quantity::angle, 2.0, -10, 10);
        p.gamma = r.quantity("gamma", quantity::angle, 2.0, -10, 10);
        if (p.kind == panel_kind::flip_map && !r.has("x")) {
            p.x = {-3.14159265358979, 3.14159265358979, render::axis_scale::linear, render::tick_kind::pi, "<i>φ</i><sub>0</sub>"};
        }
        if (p.kind == panel_kind::flip_map && !r.has("y")) {
            p.y = {-3.14159265358979, 3.14159265358979, render::axis_scale::linear, render::tick_kind::pi, "<i>γ</i><sub>0</sub>"};
        }
        break;
    }
    case panel_kind::period_trace: {
        p.sweep = read_sweep(r);
        std::vector<std::string> names;
        for (const auto& a : sim::period_approximations()) names.emplace_back(a.name);
        if (const auto* n = r.node("approximations"); n && n->as_array()) {
            for (const auto& e : *n->as_array()) {
                const std::string a(e.value_or(std::string_view{}));
                if (std::find(names.begin(), names.end(), a) == names.end())
                    r.fail_at(e, "approximations", fmt::format("unknown approximation '{}'; allowed: {}", a, fmt::join(names, ", ")));
                p.approximations.push_back(a);
            }
        } else {
            p.approximations = {"T0", "lima-arun", "bernoulli"};
        }
        if (m.kind != sim::model_kind::simple) r.fail("kind", "the period trace needs the simple model");
        break;
    }
    case panel_kind::pendulum_motion:
    case panel_kind::phase_point:
    case panel_kind::double_motion: {
        const bool two = p.kind == panel_kind::double_motion;
        if (two != m.is_double()) r.fail("kind", two ? "double-pendulum panels need the double model" : "this panel needs a single-pendulum model");
        if (auto cl = r.table("cloud", {"phi", "v", "count"})) {
            const auto ph = cl->quantities("phi", quantity::angle), v = cl->quantities("v", quantity::angular_velocity);
            if (ph.size() != 2 || v.size() != 2 || !(ph[1] > ph[0]) || !(v[1] > v[0]))
                cl->fail("phi", "expected phi = [min, max] and v = [min, max]");
            p.cloud = {ph[0], ph[1], v[0], v[1]};
            p.cloud_count = int(cl->integer("count", 10000, 4, 200000));
        }
        if (auto md = r.table("mode", {"shape", "amplitude"})) {
            const std::string shape = md->choice("shape", "in-phase", {"in-phase", "anti-phase"});
            const double a = md->quantity("amplitude", quantity::angle, 0.1, 1e-6, 0.5);
            p.mode = shape;
            p.phi = a;
        }
        if (r.has("sweep")) {
            p.sweep = read_sweep(r);
            if (m.kind != sim::model_kind::simple) r.fail("sweep", "an amplitude sweep needs the simple model");
        }
        const auto* n = r.node("starts");
        const bool generated = p.cloud_count > 0 || r.has("mode") || r.has("sweep");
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
            p.motions.push_back(st);
        }
        p.trail = r.quantity("trail", quantity::time, 1.0, 0.0, 60.0);
        if (r.has("model")) {
            p.model_kind = sim::parse_model_kind(r.choice("model", "simple", {"linear", "linear-damped", "simple", "damped"}));
            if (m.is_double()) r.fail("model", "a single-pendulum model, with a single-pendulum scene model");
        }
        const auto shown = p.model_kind.value_or(m.kind);
        p.separatrix = r.boolean("separatrix", shown == sim::model_kind::simple);
        if (auto fan = r.table("fan", {"count", "spread"})) {
            if (p.motions.empty()) r.fail("fan", "a fan needs a first start in starts");
            p.fan_count = int(fan->integer("count", 100, 2, 5000));
            p.fan_spread = fan->quantity("spread", quantity::angle, 1e-6, 1e-15, 1.0);
        }
        break;
    }
    case panel_kind::mode_shape:
        p.mode = r.choice("mode", "in-phase", {"in-phase", "anti-phase"});
        p.phi = r.quantity("phi", quantity::angle, 0.35, 0.01, 1.2);
        p.period_label = r.text("period_label", "<i>T</i>");
        check_markup_at(r, "period_label", p.period_label);
        if (!m.is_double()) r.fail("kind", "mode shapes need the double model");
        break;
    }
    return p;
}

}  // namespace

namespace {
scene parse_scene_root(const toml::table& root, const std::string& path, const parse_options& opt);
}  // namespace

scene parse_scene_file(const std::string& path, const parse_options& opt) {
    if (opt.lang != "cs" && opt.lang != "en")
        throw value_error("--lang", opt.lang, "cs, en");
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw usage_error(fmt::format("{}: no such scene file{}", path, ec ? ": " + ec.message() : ""));
    return parse_scene_root(parse_toml_file(path), path, opt);
}

scene parse_scene_text(std::string_view text, const std::string& path, const parse_options& opt) {
    if (opt.lang != "cs" && opt.lang != "en")
        throw value_error("--lang", opt.lang, "cs, en");
    return parse_scene_root(parse_toml_text(text, path), path, opt);
}

namespace {

scene parse_scene_root(const toml::table& root, const std::string& path, const parse_options& opt) {
    const table_reader top(root, path, "scene file", {"scene", "model", "style", "panel", "video"}, opt.lang);
    scene sc;
    sc.file = path;
    sc.lang = opt.lang;
    sc.name = std::filesystem::path(path).stem().string();

    std::string style_name = "thesis";
    file_loc style_loc = top.where("scene");
    if (auto s = top.table("scene", {"name", "title", "style", "size", "dpi", "formats"})) {
        sc.name = s->string("name", sc.name);
        // The name becomes file names (NAME.png, NAME.frame-000000.diff.png): it must fit the file system.
        if (sc.name.empty() || sc.name.size() > 200 || sc.name.find_first_of("/\\") != std::string::npos || sc.name.starts_with(".") ||
            std::any_of(sc.name.begin(), sc.name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
            s->fail("name", "a plain file name of 1 to 200 bytes (no '/', no leading '.', no control characters)");
        sc.title = s->text("title", "");
        style_name = s->string("style", style_name);
        if (s->has("style")) style_loc = s->where("style");
        if (s->has("size")) {
            const auto size = s->quantities("size", quantity::page_length);
            if (size.size() != 2 || !(size[0] >= 36 && size[1] >= 36 && size[0] <= 14400 && size[1] <= 14400))
                s->fail("size", "expected [width, height], each from 36pt (1.27cm) to 14400pt (5.08m), e.g. [\"15cm\", \"9cm\"]");
            sc.width_pt = size[0];
            sc.height_pt = size[1];
        }
        sc.dpi = s->quantity("dpi", quantity::resolution, sc.dpi, 10, 2400);
        if (s->has("formats")) {
            sc.formats.clear();
            const auto* arr = s->node("formats")->as_array();
            if (!arr || arr->empty()) s->fail("formats", fmt::format("expected a non-empty array of: {}", render::format_names));
            for (const auto& e : *arr) {
                const auto f = e.is_string() ? render::parse_format(e.as_string()->get()) : std::nullopt;
                if (!f) s->fail_at(e, "formats", fmt::format("allowed: {}", render::format_names));
                sc.formats.push_back(*f);
            }
        }
    }
    if (auto v = top.table("video", {"size", "fps", "duration", "crf", "preset", "format"})) {
        sc.animation = true;
        auto& vs = sc.video;
        if (v->has("size")) {
            const auto size = v->quantities("size", quantity::plain);
            if (size.size() != 2 || size[0] != std::floor(size[0]) || size[1] != std::floor(size[1]) || size[0] < 16 ||
                size[1] < 16 || size[0] > 7680 || size[1] > 4320 || int(size[0]) % 2 || int(size[1]) % 2)
                v->fail("size", "expected [width, height] in pixels, even, from 16 to 7680 x 4320");
            vs.width = int(size[0]);
            vs.height = int(size[1]);
        }
        if (const auto* f = v->node("fps")) {
            if (f->is_integer()) {
                vs.fps_num = int(v->integer("fps", 30, 1, 240));
            } else if (const auto* arr = f->as_array(); arr && arr->size() == 2 && (*arr)[0].is_integer() && (*arr)[1].is_integer()) {
                // Checked as 64-bit values: a cast first would wrap 4294967326 to 30.
                const std::int64_t num = (*arr)[0].value_or(std::int64_t{0}), den = (*arr)[1].value_or(std::int64_t{0});
                if (num < 1 || den < 1 || num > 1000000 || den > 1000000 || double(num) / double(den) > 240 || double(num) / double(den) < 1)
                    v->fail("fps", "a rate from 1 to 240 frames per second, numerator and denominator from 1 to 1000000");
                vs.fps_num = int(num);
                vs.fps_den = int(den);
            } else {
                v->fail("fps", "an integer, or [numerator, denominator] such as [30000, 1001]");
            }
        }
        const double duration = v->quantity("duration", quantity::time, 5.0, 0.01, 1e9);
        const double frames = std::round(duration * vs.fps_num / vs.fps_den);
        if (frames < 1) v->fail("duration", "at least one frame");
        if (frames > double(opt.limits.max_frames))
            v->fail("duration", fmt::format("{:.4g} frames at {:g} frames/s; at most {} (a shorter duration, or raise --max-frames)", frames,
                                            double(vs.fps_num) / vs.fps_den, opt.limits.max_frames));
        vs.frames = static_cast<long long>(frames);
        vs.crf = int(v->integer("crf", 20, 0, 51));
        vs.preset = v->choice("preset", "veryfast", {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow"});
        vs.format = v->choice("format", "mp4", {"mp4", "webm", "png"});
        // A frame is drawn at 1 pt = 1 pixel.
        sc.width_pt = vs.width;
        sc.height_pt = vs.height;
        sc.dpi = 72;
    }
    if (opt.dpi > 0 && !sc.animation) sc.dpi = opt.dpi;
    if (sc.width_pt * sc.dpi / 72 * sc.height_pt * sc.dpi / 72 > opt.limits.max_pixels)
        top.fail("scene", fmt::format("the PNG would have {:.3g} pixels; at most {:.3g} (lower dpi or size, or raise --max-pixels)",
                                      sc.width_pt * sc.dpi / 72 * sc.height_pt * sc.dpi / 72, opt.limits.max_pixels));
    if (!opt.style_override.empty()) {
        style_name = opt.style_override;
        style_loc = file_loc{};  // "<command line>"
    }
    try {
        sc.style = load_style(style_name, opt.style_dirs);
    } catch (const usage_error& e) {
        throw usage_error(fmt::format("{}: {}", style_loc.str(), e.what()));
    }
    if (auto s = top.table("style", style_keys())) apply_style(*s, sc.style);

    if (auto m = top.table("model", {"kind", "l", "g", "c", "m1", "m2", "l1", "l2"})) {
        std::vector<std::string> names{"linear", "linear-damped", "simple", "damped", "double"};
        sc.model.kind = *sim::parse_model_kind(m->choice("kind", "simple", names));
        sc.model.l = m->quantity("l", quantity::length, 1.0, 1e-6, 1e6);
        sc.model.g = m->quantity("g", quantity::acceleration, 9.8, 1e-6, 1e6);
        sc.model.c = m->quantity("c", quantity::rate, 0.0, 0.0, 1e6);
        sc.model.m1 = m->quantity("m1", quantity::mass, 1.0, 1e-9, 1e9);
        sc.model.m2 = m->quantity("m2", quantity::mass, 1.0, 1e-9, 1e9);
        sc.model.l1 = m->quantity("l1", quantity::length, 1.0, 1e-6, 1e6);
        sc.model.l2 = m->quantity("l2", quantity::length, 1.0, 1e-6, 1e6);
        if (sc.model.c > 0 && !sc.model.is_damped()) m->fail("c", "damping needs kind = \"linear-damped\" or \"damped\"");
    }
    const auto* panels = root.get("panel");
    if (!panels) top.fail("panel", "a scene needs at least one [[panel]]");
    const auto* arr = panels->as_array();
    if (!arr || !arr->is_array_of_tables()) top.fail("panel", "expected [[panel]] tables");
    int index = 0;
    for (const auto& e : *arr) {
        sc.panels.push_back(read_panel(*e.as_table(), path, ++index, opt.lang, sc.model));
        const auto kd = sc.panels.back().kind;
        const bool animated = kd == panel_kind::pendulum_motion || kd == panel_kind::phase_point || kd == panel_kind::double_motion ||
                              kd == panel_kind::period_trace;
        if (animated != sc.animation)
            throw usage_error(fmt::format("{}: [[panel]] {}: kind: {}", sc.panels.back().loc.str(), index,
                                          animated ? "an animation panel needs a [video] table in the scene"
                                                   : "a figure panel cannot be part of an animation (a scene with [video])"));
    }
    check_scene_limits(sc, opt.limits);
    return sc;
}

}  // namespace

}  // namespace kyvadlo::scene
