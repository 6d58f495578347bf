#include "scene/fuzz_dictionary.hpp"

#include "core/units.hpp"
#include "scene/keys.hpp"
#include "scene/panels/panel_unit.hpp"

#include <set>
#include <string_view>

#include <fmt/format.h>

namespace kyvadlo::scene {

namespace {

void add_keys(std::set<std::string>& words, const std::vector<key_decl>& keys, const std::string& table) {
    for (const auto& k : keys) {
        words.insert(k.name);
        if (k.type == "array of tables") words.insert("[[" + table + "." + k.name + "]]");
        if (k.value)
            for (const auto& c : k.value->choices) words.insert("\"" + c + "\"");
        add_keys(words, k.keys, table + "." + k.name);
    }
}

std::string escaped(std::string_view w) {
    std::string out;
    for (unsigned char c : w) {
        if (c == '"' || c == '\\') out += fmt::format("\\{}", char(c));
        else if (c < 0x20 || c > 0x7e) out += fmt::format("\\x{:02X}", c);
        else out += char(c);
    }
    return out;
}

}  // namespace

std::string fuzz_dictionary() {
    std::set<std::string> words;
    for (const auto& k : top_level_keys()) words.insert(k.name);
    for (const auto* t : {&scene_table(), &video_table(), &model_table(), &style_table()}) {
        words.insert("[" + t->name + "]");
        add_keys(words, t->keys, t->name);
    }
    words.insert("[[text]]");
    add_keys(words, text_table().keys, "text");
    words.insert("[[panel]]");
    for (const auto* u : panel_units()) {
        words.insert("\"" + u->decl.name + "\"");
        add_keys(words, u->decl.keys, "panel");
    }
    // Units, as the quantities accept them after a number ("170deg", "15cm", "pi/2").
    for (auto q : {quantity::angle, quantity::angular_velocity, quantity::length, quantity::time, quantity::mass, quantity::acceleration,
                   quantity::rate, quantity::page_length, quantity::resolution})
        for (auto& u : unit_names(q)) words.insert(std::move(u));
    words.insert("pi");
    std::string out = "# The words of kyvadlo's scene files, from its declarations (scene::fuzz_dictionary).\n";
    std::size_t n = 0;
    for (const auto& w : words)
        if (!w.empty()) out += fmt::format("w{}=\"{}\"\n", n++, escaped(w));
    return out;
}

}  // namespace kyvadlo::scene
