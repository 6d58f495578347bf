// What a scene file may say, declared once: every table's keys with type, unit, default, allowed
// values and meaning. The parser reads exactly these keys (tests/scene/test_scene_keys.cpp),
// `kyvadlo explain` prints them and docs/scene-keys.md is generated from them.
#pragma once

#include "core/units.hpp"

#include <optional>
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
    // What the parse reads the value through (table_reader's overloads that take a key_decl),
    // set by number_key, integer_key, boolean_key and choice_key, which also write the strings
    // above from it, so that the default and range are written once.
    struct value_decl {
        enum class of { number, integer, boolean, choice } kind = of::number;
        kyvadlo::quantity q = kyvadlo::quantity::plain;  // numbers
        double lo = 0, hi = 0;                           // numbers and integers, inclusive
        std::optional<double> def{};                     // numbers, integers, booleans (0, 1); none: required or computed
        std::vector<std::string> choices{};              // choices; the default is choices' `choice_def`
        std::string choice_def{};
        // The default as a scene file writes it ("300", "true", "\"none\""); "" without one.
        std::string toml() const;
    };
    std::optional<value_decl> value{};
};

// A number of quantity q (a bare number in its SI unit) in [lo, hi] with default `def`; `type`
// names it as the docs do ("time", "angle", "number").
key_decl number_key(std::string name, std::string type, kyvadlo::quantity q, double def, double lo, double hi, std::string meaning);
// The same without one default: `def_text` says what it is ("required", "the energies'").
key_decl number_key(std::string name, std::string type, kyvadlo::quantity q, std::string def_text, double lo, double hi,
                    std::string meaning);
key_decl integer_key(std::string name, long long def, long long lo, long long hi, std::string meaning);
// The same without one default: `def_text` says what it is.
key_decl integer_key(std::string name, std::string def_text, long long lo, long long hi, std::string meaning);
key_decl boolean_key(std::string name, bool def, std::string meaning);
// A boolean whose default depends on the panel (the model): `def_text` says how. (Its own name:
// a string literal would convert to bool before std::string.)
key_decl computed_boolean_key(std::string name, std::string def_text, std::string meaning);
key_decl choice_key(std::string name, std::string def, std::vector<std::string> choices, std::string meaning);
// A choice whose default depends on the scene (the style's): `def_text` says how.
key_decl computed_choice_key(std::string name, std::string def_text, std::vector<std::string> choices, std::string meaning);
// The key with its allowed values, or its unit, said otherwise than the builders say them (a
// condition on other keys, degrees as a plain number).
key_decl with_allowed(key_decl k, std::string allowed);
key_decl with_unit(key_decl k, std::string unit);
// A number as the declarations write it: 0.001, 1e6, -37.5.
std::string short_number(double x);

struct table_decl {
    std::string name;      // "scene", "video", ...; or a panel kind as scene files write it
    std::string summary;   // one sentence
    std::vector<key_decl> keys;
    std::string example{};  // panels: a small scene file that uses the kind
    std::string picture{};  // panels: its rendered picture, relative to docs/
};

// The key called `name` of the table, which declares it (else std::logic_error: a bug).
const key_decl& key_of(const table_decl& t, std::string_view name);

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
