// A panel kind as one unit: its declared keys, its parse and whether it draws a figure or the
// frames of an animation. Every kind is listed once in registry.cpp.
#pragma once

#include "render/figure.hpp"
#include "scene/keys.hpp"
#include "scene/panels/animation_panel.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"
#include "sim/integrate.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::scene {

// A figure panel whose work splits by rows of a grid of starts (`kyvadlo render --shard`):
// shard I of N computes a band of rows, `kyvadlo merge` joins them into panel_spec::joined_rows.
struct row_shards {
    long (*rows)(const panel_spec& p);
    long (*columns)(const panel_spec& p);
    // The values of rows [r0, r1), row-major.
    std::vector<double> (*compute)(const scene& sc, const panel_spec& p, long r0, long r1);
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

struct panel_unit {
    bool animated;   // draws the frames of an animation (a scene with [video]), not a figure
    table_decl decl;  // decl.name is the kind as a scene file writes it; keys beyond the common ones
    // Reads the kind's own keys (its axes and legend among them) into p; `m` is the scene's model.
    void (*parse)(const table_reader& r, panel_spec& p, const sim::model& m);
    // A figure panel's content: asks the simulation stage for what the panel shows and fills
    // `out` (and the figure's notes). nullptr for animation panels, drawn frame by frame.
    void (*build)(const scene& sc, const panel_spec& p, render::panel& out, render::figure& fig) = nullptr;
    // About how many integration steps the panel needs (limits.hpp); nullptr: closed forms only.
    double (*steps)(const scene& sc, const panel_spec& p) = nullptr;
    // Pixels a radian of angle moves on the panel, `w` x `h` pixels large; nullptr: no angle moves.
    double (*pixels_per_radian)(const panel_spec& p, double w, double h) = nullptr;
    // Animation panels: the motions the panel shows, appended to `motions` (pp.m is the panel's
    // model), and its note; nullptr: none.
    void (*plan)(const scene& sc, const std::vector<double>& times, panel_plan& pp, std::vector<sim::motion>& motions) = nullptr;
    // What does not move, computed while the motions integrate; nullptr: nothing.
    void (*prepare)(panel_plan& pp) = nullptr;
    // The panel in one frame: its axes and layers, the still ones first (panel::fixed_layers).
    void (*draw_frame)(const frame_view& f, const panel_plan& pp, render::panel& out) = nullptr;
    // Whether a trail is drawn, which keeps that many frames of states alive; nullptr: none.
    bool (*keeps_trail)(const panel_spec& p) = nullptr;
    // Curves the panel strokes (level curves, trajectories), for the scene's limit; nullptr: few.
    double (*curves)(const panel_spec& p) = nullptr;
    // Cells of a grid of integrated starts, for the scene's limit; nullptr: none.
    double (*grid_cells)(const panel_spec& p) = nullptr;
    // Each curve computed again with its error estimate on, where curves draw more than
    // angles (sim_log's records cover angles); nullptr: none.
    std::vector<curve_report> (*curve_reports)(const scene& sc, const panel_spec& p) = nullptr;
    // How the panel's work is sharded; nullptr: the panel is one piece.
    const row_shards* shards = nullptr;
};

// Every panel kind, in the order `kyvadlo explain` lists them.
const std::vector<const panel_unit*>& panel_units();
// The unit of a kind written in a scene file, or nullptr.
const panel_unit* find_panel_unit(std::string_view name);

// Keys every panel has (kind, position, title), read by the scene parser before the kind's own.
const std::vector<key_decl>& common_panel_keys();

}  // namespace kyvadlo::scene
