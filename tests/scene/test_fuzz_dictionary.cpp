// The fuzzer's dictionary is generated from the declarations: well-formed for libFuzzer, and
// holding every kind, every key of every table and kind, and every choice.
#include "scene/fuzz_dictionary.hpp"
#include "scene/keys.hpp"
#include "scene/panels/panel_unit.hpp"

#include <doctest/doctest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>

using namespace kyvadlo;

namespace {

// The dictionary's words, unescaped; every line checked against libFuzzer's grammar.
std::set<std::string> words() {
    std::istringstream in(scene::fuzz_dictionary());
    const std::regex entry(R"re(w[0-9]+="((?:[\x20-\x21\x23-\x5b\x5d-\x7e]|\\\\|\\"|\\x[0-9A-F]{2})+)")re");
    std::set<std::string> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.starts_with("#")) continue;
        std::smatch m;
        INFO(line);
        REQUIRE(std::regex_match(line, m, entry));
        const std::string v = m[1];
        std::string w;
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (v[i] != '\\') w += v[i];
            else if (v[i + 1] == 'x') w += char(std::stoi(v.substr(i + 2, 2), nullptr, 16)), i += 3;
            else w += v[++i];
        }
        CHECK(out.insert(w).second);
    }
    return out;
}

void check_keys(const std::set<std::string>& all, const std::vector<scene::key_decl>& keys) {
    for (const auto& k : keys) {
        INFO(k.name);
        CHECK(all.count(k.name) == 1);
        if (k.value)
            for (const auto& c : k.value->choices) CHECK(all.count("\"" + c + "\"") == 1);
        check_keys(all, k.keys);
    }
}

}  // namespace

TEST_CASE("fuzz dictionary: every kind, table, key and choice, in libFuzzer's format") {
    const auto all = words();
    for (const char* h : {"[scene]", "[video]", "[model]", "[style]", "[[text]]", "[[panel]]", "[[video.segment]]", "[[panel.curve]]",
                          "[[panel.annotation]]", "°", "deg", "cm", "pi"})
        CHECK(all.count(h) == 1);
    for (const auto* u : scene::panel_units()) {
        INFO(u->decl.name);
        CHECK(all.count("\"" + u->decl.name + "\"") == 1);
        check_keys(all, u->decl.keys);
    }
    for (const auto* t : {&scene::scene_table(), &scene::video_table(), &scene::model_table(), &scene::style_table(), &scene::text_table()})
        check_keys(all, t->keys);
    CHECK(all.count("\"driven\"") == 1);  // a model kind, among [model] kind's choices
}
