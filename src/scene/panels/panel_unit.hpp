// A panel kind as one unit: its declared keys, its parse and whether it draws a figure or the
// frames of an animation. Every kind is listed once in registry.cpp.
#pragma once

#include "scene/keys.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

#include <string_view>
#include <vector>

namespace kyvadlo::scene {

struct panel_unit {
    panel_kind kind;
    bool animated;   // draws the frames of an animation (a scene with [video]), not a figure
    table_decl decl;  // decl.name is the kind as a scene file writes it; keys beyond the common ones
    // Reads the kind's own keys (its axes and legend among them) into p; `m` is the scene's model.
    void (*parse)(const table_reader& r, panel_spec& p, const sim::model& m);
};

// Every panel kind, in the order `kyvadlo explain` lists them.
const std::vector<const panel_unit*>& panel_units();
// The unit of a kind written in a scene file, or nullptr.
const panel_unit* find_panel_unit(std::string_view name);
const panel_unit& unit_of(panel_kind kind);

// Keys every panel has (kind, position, title), read by the scene parser before the kind's own.
const std::vector<key_decl>& common_panel_keys();

}  // namespace kyvadlo::scene
