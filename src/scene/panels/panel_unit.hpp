// A panel kind as one unit: its declared keys, its parse and whether it draws a figure or the
// frames of an animation. A kind is written as a `kind<Options>` whose hooks receive its own
// options typed; make_unit turns it into the panel_unit the scene stage calls without knowing
// the kind. Every kind is listed once in registry.cpp.
#pragma once

#include "render/figure.hpp"
#include "scene/keys.hpp"
#include "scene/panels/animation_panel.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"
#include "sim/integrate.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

namespace kyvadlo::scene {

// A figure panel whose work splits by rows of a grid of starts (`kyvadlo render --shard`):
// shard I of N computes a band of rows, `kyvadlo merge` joins them into panel_spec::joined_rows.
struct row_shards {
    std::function<long(const panel_spec& p)> rows;
    std::function<long(const panel_spec& p)> columns;
    // The values of rows [r0, r1), row-major.
    std::function<std::vector<double>(const scene& sc, const panel_spec& p, long r0, long r1)> compute;
};

// What one curve of a panel was computed with and how far its drawn quantity may be off
// (kyvadlo bench scenes).
struct curve_report {
    std::string quantity;  // what the curve draws ("phi", "energy-error", ...)
    std::string unit;      // of the error: "rad", "rad/s", "J", "relative", ...
    sim::method used = sim::method::automatic;
    double tol = 0, step = 0;
    std::size_t samples = 0;
    double error = 0;      // estimated largest error of the quantity, in `unit`
};

// What the scene stage calls, the kind's options already erased (make_unit below fills it).
struct panel_unit {
    bool animated = false;  // draws the frames of an animation (a scene with [video]), not a figure
    bool axes = false;      // has x and y axes, and with them the axes' keys (axes_keys)
    bool driven = false;    // takes the driven model (and only it); the other kinds refuse it
    bool also_driven = false;  // takes the driven model beside the others
    table_decl decl;        // decl.name is the kind as a scene file writes it; keys beyond the common ones
    std::function<void(const table_reader& r, panel_spec& p, const sim::model& m)> parse;
    std::function<void(const scene& sc, const panel_spec& p, render::panel& out, render::figure& fig)> build;
    std::function<double(const scene& sc, const panel_spec& p)> steps;
    std::function<double(const panel_spec& p, double w, double h)> pixels_per_radian;
    std::function<void(const scene& sc, const std::vector<double>& times, panel_plan& pp, std::vector<sim::motion>& motions)> plan;
    std::function<void(panel_plan& pp)> prepare;
    std::function<void(const frame_view& f, const panel_plan& pp, render::panel& out)> draw_frame;
    std::function<bool(const panel_spec& p)> keeps_trail;
    std::function<void(const scene& sc, panel_plan& pp, const std::vector<sim::motion>& motions)> fit;
    std::function<void(const panel_plan& pp, const sim::state4& x, std::array<double, 4>& box)> reach;
    std::function<double(const panel_spec& p)> curves;
    std::function<double(const panel_spec& p)> grid_cells;
    std::function<std::vector<curve_report>(const scene& sc, const panel_spec& p)> curve_reports;
    std::optional<row_shards> shards;  // empty: the panel is one piece
};

// A panel kind as its unit writes it, with designated initializers naming its hooks. O is the
// kind's options (derived from panel_options): make_unit creates them before `parse` fills them,
// and every other hook receives them typed. A hook left empty means the kind has no such work.
template <class O>
struct kind {
    bool animated = false;  // draws the frames of an animation (a scene with [video]), not a figure
    // Has x and y axes (p.x, p.y, read by its parse in the units its annotations are written
    // in): the kind then takes the axes' keys, `legend` and [[panel.annotation]], which the scene
    // parser reads and the figure and every frame draw, with no code of the kind's own.
    bool axes = false;
    // Shows the driven pendulum: the scene parser gives these kinds only the driven model and
    // the others never it, so that no other kind's code meets an equation that depends on t.
    bool driven = false;
    // Shows any single pendulum's motion, the driven one's too (with [model] drive_steps): the
    // scene parser gives these kinds the driven models beside the others.
    bool also_driven = false;
    table_decl decl;        // decl.name is the kind as a scene file writes it; keys beyond the common ones
    // Reads the kind's own keys (its axes and legend among them) into p and own; `m` is the
    // scene's model.
    std::function<void(const table_reader& r, panel_spec& p, O& own, const sim::model& m)> parse;
    // A figure panel's content: asks the simulation stage for what the panel shows and fills
    // `out` (and the figure's notes). Empty for animation panels, drawn frame by frame.
    std::function<void(const scene& sc, const panel_spec& p, const O& own, render::panel& out, render::figure& fig)> build = {};
    // About how many integration steps the panel needs (limits.hpp); empty: closed forms only.
    std::function<double(const scene& sc, const panel_spec& p, const O& own)> steps = {};
    // Pixels a radian of angle moves on the panel, `w` x `h` pixels large; empty: no angle moves.
    std::function<double(const panel_spec& p, const O& own, double w, double h)> pixels_per_radian = {};
    // Animation panels: the motions the panel shows, appended to `motions` (pp.m is the panel's
    // model), and its note.
    std::function<void(const scene& sc, const std::vector<double>& times, panel_plan& pp, const O& own, std::vector<sim::motion>& motions)> plan = {};
    // What does not move, computed while the motions integrate.
    std::function<void(panel_plan& pp, const O& own)> prepare = {};
    // The panel in one frame: its axes and layers, the still ones first (render::layer::moving).
    std::function<void(const frame_view& f, const panel_plan& pp, const O& own, render::panel& out)> draw_frame = {};
    // Whether a trail is drawn, which keeps that many frames of states alive.
    std::function<bool(const panel_spec& p, const O& own)> keeps_trail = {};
    // Rig panels, drawn at one scale for the whole video: `fit` measures the panel's drawing
    // area (and what it draws beside the motion) before the frames, and `reach` widens the box
    // [x0, x1, y0, y1] (m) to what state x puts on the panel; the scene stage computes the
    // motions through once before the frames for the box.
    std::function<void(const scene& sc, panel_plan& pp, const O& own, const std::vector<sim::motion>& motions)> fit = {};
    std::function<void(const panel_plan& pp, const O& own, const sim::state4& x, std::array<double, 4>& box)> reach = {};
    // Curves the panel strokes (level curves, trajectories), for the scene's limit; empty: few.
    std::function<double(const panel_spec& p, const O& own)> curves = {};
    // Cells of a grid of integrated starts, for the scene's limit.
    std::function<double(const panel_spec& p, const O& own)> grid_cells = {};
    // Each curve computed again with its error estimate on, where curves draw more than
    // angles (sim_log's records cover angles).
    std::function<std::vector<curve_report>(const scene& sc, const panel_spec& p, const O& own)> curve_reports = {};
    // Sharding by rows of a grid of starts: the grid's rows and columns and the values of rows
    // [r0, r1), row-major; all three or none.
    std::function<long(const panel_spec& p, const O& own)> shard_rows = {};
    std::function<long(const panel_spec& p, const O& own)> shard_columns = {};
    std::function<std::vector<double>(const scene& sc, const panel_spec& p, const O& own, long r0, long r1)> shard_compute = {};
};

// What every kind with axes takes beyond its own keys: `legend` and [[panel.annotation]].
std::vector<key_decl> axes_keys();

namespace detail {
// The options of a panel of this kind: its parse (through make_unit) created them as exactly O,
// so the type is checked once for what it is, not searched for.
template <class O> const O& own(const panel_spec& p) {
    if (!p.own) throw std::logic_error("panel options of another kind");
    const auto& o = *p.own;  // named first: typeid of a dereference is evaluated, which clang warns of
    if (typeid(o) != typeid(O)) throw std::logic_error("panel options of another kind");
    return static_cast<const O&>(o);
}
}  // namespace detail

template <class O>
panel_unit make_unit(kind<O> k) {
    using detail::own;
    panel_unit u;
    u.animated = k.animated;
    u.axes = k.axes;
    u.driven = k.driven;
    u.also_driven = k.also_driven;
    u.decl = std::move(k.decl);
    if (k.axes)
        for (auto& key : axes_keys()) {
            if (find_key(u.decl.keys, key.name)) throw std::logic_error("kind " + u.decl.name + " declares its axes' key " + key.name);
            u.decl.keys.push_back(std::move(key));
        }
    u.parse = [f = std::move(k.parse)](const table_reader& r, panel_spec& p, const sim::model& m) { f(r, p, p.set_options<O>(), m); };
    if (auto f = std::move(k.build))
        u.build = [f](const scene& sc, const panel_spec& p, render::panel& out, render::figure& fig) { f(sc, p, own<O>(p), out, fig); };
    if (auto f = std::move(k.steps)) u.steps = [f](const scene& sc, const panel_spec& p) { return f(sc, p, own<O>(p)); };
    if (auto f = std::move(k.pixels_per_radian))
        u.pixels_per_radian = [f](const panel_spec& p, double w, double h) { return f(p, own<O>(p), w, h); };
    if (auto f = std::move(k.plan))
        u.plan = [f](const scene& sc, const std::vector<double>& times, panel_plan& pp, std::vector<sim::motion>& motions) {
            f(sc, times, pp, own<O>(*pp.spec), motions);
        };
    if (auto f = std::move(k.prepare)) u.prepare = [f](panel_plan& pp) { f(pp, own<O>(*pp.spec)); };
    if (auto f = std::move(k.draw_frame))
        u.draw_frame = [f, axes = k.axes](const frame_view& fv, const panel_plan& pp, render::panel& out) {
            f(fv, pp, own<O>(*pp.spec), out);
            if (axes) out.legend = pp.spec->legend;  // a figure's panels take it in frame_of
        };
    if (auto f = std::move(k.keeps_trail)) u.keeps_trail = [f](const panel_spec& p) { return f(p, own<O>(p)); };
    if (bool(k.fit) != bool(k.reach)) throw std::logic_error("a rig kind has both fit and reach");
    if (auto f = std::move(k.fit))
        u.fit = [f](const scene& sc, panel_plan& pp, const std::vector<sim::motion>& motions) { f(sc, pp, own<O>(*pp.spec), motions); };
    if (auto f = std::move(k.reach))
        u.reach = [f](const panel_plan& pp, const sim::state4& x, std::array<double, 4>& box) { f(pp, own<O>(*pp.spec), x, box); };
    if (auto f = std::move(k.curves)) u.curves = [f](const panel_spec& p) { return f(p, own<O>(p)); };
    if (auto f = std::move(k.grid_cells)) u.grid_cells = [f](const panel_spec& p) { return f(p, own<O>(p)); };
    if (auto f = std::move(k.curve_reports))
        u.curve_reports = [f](const scene& sc, const panel_spec& p) { return f(sc, p, own<O>(p)); };
    if (bool(k.shard_rows) != bool(k.shard_compute) || bool(k.shard_columns) != bool(k.shard_compute))
        throw std::logic_error("a kind shards with all of shard_rows, shard_columns and shard_compute");
    if (k.shard_compute)
        u.shards = row_shards{[f = k.shard_rows](const panel_spec& p) { return f(p, own<O>(p)); },
                              [f = k.shard_columns](const panel_spec& p) { return f(p, own<O>(p)); },
                              [f = k.shard_compute](const scene& sc, const panel_spec& p, long r0, long r1) { return f(sc, p, own<O>(p), r0, r1); }};
    return u;
}

// Every panel kind, in the order `kyvadlo explain` lists them.
const std::vector<const panel_unit*>& panel_units();
// The unit of a kind written in a scene file, or nullptr.
const panel_unit* find_panel_unit(std::string_view name);

// A kind's declared key, for a command that takes the same value on its command line (the range
// and default are the declaration's); std::logic_error when the kind has no such key.
const key_decl& declared_panel_key(std::string_view kind, std::string_view key);

// Keys every panel has (kind, position, title), read by the scene parser before the kind's own.
const std::vector<key_decl>& common_panel_keys();

}  // namespace kyvadlo::scene
