// What a scene file may say, declared once: every table's keys with type, unit, default, allowed
// values and meaning. The parser reads exactly these keys (tests/scene/test_scene_keys.cpp),
// `kyvadlo explain` prints them and docs/scene-keys.md is generated from them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace kyvadlo::scene {

struct key_decl {
    std::string name;              // as written in a scene file
    std::string type;              // "number", "angle", "text", "[min, max] of angles", "table", ...
    std::string unit;              // what a bare number means ("rad", "s"); "" when unitless
    std::string def;               // the default, or "required"
    std::string allowed;           // the range or the choices; "" when any value of the type
    std::string meaning;           // one line
    std::vector<key_decl> keys{};  // a table's own keys (an axis, a cloud, ...)
};

struct table_decl {
    std::string name;      // "scene", "video", ...; or a panel kind as scene files write it
    std::string summary;   // one sentence
    std::vector<key_decl> keys;
    std::string example{};  // panels: a small scene file that uses the kind
    std::string picture{};  // panels: its rendered picture, relative to docs/
};

// The names of `keys`, in order.
std::vector<std::string> key_names(const std::vector<key_decl>& keys);
// The key called `name` in `keys`, or nullptr.
const key_decl* find_key(const std::vector<key_decl>& keys, std::string_view name);

// The top-level tables: [scene], [video], [model], [style], [[text]].
const table_decl& scene_table();
const table_decl& video_table();
const table_decl& model_table();
const table_decl& style_table();
// [[text]], any number at the top of a scene.
const table_decl& text_table();
// The keys a scene file may have at its top (the tables and [[panel]]).
const std::vector<key_decl>& top_level_keys();

}  // namespace kyvadlo::scene
