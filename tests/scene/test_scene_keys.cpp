// The declarations are the parser: every key a parse looks up is declared, every declared key is
// looked up by some parse of the scenes in scenes/ and of each kind's example, and each kind's
// example is a scene of that kind.
#include "core/error.hpp"
#include "scene/explain.hpp"
#include "scene/keys.hpp"
#include "scene/panels/panel_unit.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace kyvadlo;

namespace {

namespace fs = std::filesystem;

scene::parse_options opts() {
    scene::parse_options o;
    o.lang = "en";
    o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return o;
}

// Where a kind's example is parsed as if it lay: in scenes/examples/, beside the data files the
// data panel's example reads.
std::string example_path(const scene::panel_unit& u) {
    return std::string(KYVADLO_SOURCE_DIR) + "/scenes/examples/" + u.decl.name + "-example.toml";
}

// Declared keys by table: "top", "scene", ..., a panel kind, and "KIND.x" for a sub-table.
// The annotation tables are one declaration shared by every kind with axes (its parse is one
// for all of them): their keys count as one table, "annotation".
using key_sets = std::map<std::string, std::set<std::string>>;

std::string pooled(const std::string& table) {
    if (table.ends_with(".annotation")) return "annotation";
    // An axis's ticks table is read by one function for every axis of every kind.
    if (table.ends_with(".x.ticks") || table.ends_with(".y.ticks")) return "axis.ticks";
    return table;
}

void declare(key_sets& d, const std::string& table, const std::vector<scene::key_decl>& keys) {
    for (const auto& k : keys) {
        d[pooled(table)].insert(k.name);
        if (!k.keys.empty()) declare(d, table + "." + k.name, k.keys);
    }
}

key_sets declared() {
    key_sets d;
    declare(d, "top", scene::top_level_keys());
    for (const auto* t : {&scene::scene_table(), &scene::video_table(), &scene::model_table(), &scene::style_table(), &scene::text_table()})
        declare(d, t->name, t->keys);
    for (const auto* u : scene::panel_units()) {
        declare(d, u->decl.name, scene::common_panel_keys());
        declare(d, u->decl.name, u->decl.keys);
    }
    return d;
}

// Parses a scene (a file when text is empty) and returns the keys its parse looked up, by
// declared table.
key_sets looked_up(const std::string& text, const std::string& name) {
    std::vector<std::pair<std::string, std::string>> raw;
    scene::set_key_observer([&](const std::string& context, std::string_view key) { raw.emplace_back(context, key); });
    scene::scene sc;
    try {
        sc = text.empty() ? scene::parse_scene_file(name, opts()) : scene::parse_scene_text(text, name, opts());
    } catch (...) {
        scene::set_key_observer(nullptr);
        throw;
    }
    scene::set_key_observer(nullptr);
    key_sets seen;
    for (const auto& [context, key] : raw) {
        std::string table;
        if (context == scene::top_level_context) table = "top";
        else if (context.starts_with("[") && !context.starts_with("[[")) table = context.substr(1, context.find(']') - 1) + context.substr(context.find(']') + 1);
        else if (context == "style") table = "style";  // a style file: the same keys as [style]
        else if (context.starts_with("[[")) {
            // An array's table, named by its header and index, the last one innermost:
            // "[[text]] 2" -> "text", "[[video.segment]] 3" -> "video.segment", "[[panel]] 2.x"
            // -> "KIND.x", "[[panel]] 2, [[panel.curve]] 1" -> "KIND.curve".
            const auto open = context.rfind("[["), close = context.find("]] ", open);
            REQUIRE(close != std::string::npos);
            const auto digits = context.find_first_not_of("0123456789", close + 3);
            REQUIRE(std::stoul(context.substr(close + 3)) >= 1);
            table = context.substr(open + 2, close - open - 2) + (digits == std::string::npos ? "" : context.substr(digits));
            if (table == "panel" || table.starts_with("panel.")) {
                REQUIRE(context.starts_with("[[panel]] "));
                const std::size_t index = std::stoul(context.substr(10));
                REQUIRE(index >= 1);
                REQUIRE(index <= sc.panels.size());
                table = sc.panels[index - 1].unit->decl.name + table.substr(5);
            }
        } else {
            FAIL("a reader with an unexpected context: " << context);
        }
        seen[pooled(table)].insert(key);
    }
    return seen;
}

}  // namespace

TEST_CASE("scene keys: the parse reads exactly the declared keys") {
    const key_sets decl = declared();
    key_sets seen;
    const auto add = [&](const key_sets& s) {
        for (const auto& [t, keys] : s) seen[t].insert(keys.begin(), keys.end());
    };
    int parsed = 0;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(KYVADLO_SOURCE_DIR) / "scenes")) {
        if (e.path().extension() != ".toml") continue;
        INFO(e.path().string());
        add(looked_up("", e.path().string()));
        ++parsed;
    }
    CHECK(parsed >= 20);
    for (const auto* u : scene::panel_units()) {
        INFO(u->decl.name);
        add(looked_up(u->decl.example, example_path(*u)));
    }
    // Read before the kind is known (it decides the keys), so not through a table_reader.
    for (const auto* u : scene::panel_units()) seen[u->decl.name].insert("kind");

    for (const auto& [table, keys] : seen)
        for (const auto& k : keys) {
            INFO(table << ": " << k);
            CHECK_MESSAGE(decl.count(table) == 1, "looked up in a table that is not declared");
            if (decl.count(table)) CHECK_MESSAGE(decl.at(table).count(k) == 1, "parsed but not declared");
        }
    for (const auto& [table, keys] : decl)
        for (const auto& k : keys) {
            INFO(table << ": " << k);
            CHECK_MESSAGE((seen.count(table) && seen.at(table).count(k)), "declared but never looked up by a parse");
        }
}

TEST_CASE("scene keys: a lookup of an undeclared key is a bug the reader reports") {
    const toml::table t = scene::parse_toml_text("a = 1\n", "t.toml");
    const scene::table_reader r(t, "t.toml", "[test]", {"a", "b"}, "en");
    CHECK(r.integer("a", 0, 0, 9) == 1);
    CHECK(!r.has("b"));
    CHECK_THROWS_AS(r.has("c"), std::logic_error);
    CHECK_THROWS_AS(r.quantity("c", quantity::time, 1, 0, 2), std::logic_error);
}

TEST_CASE("scene keys: every kind has a summary, an example of its own kind and a picture") {
    std::set<std::string> names;
    for (const auto* u : scene::panel_units()) {
        INFO(u->decl.name);
        CHECK(names.insert(u->decl.name).second);
        CHECK(!u->decl.summary.empty());
        CHECK(fs::exists(fs::path(KYVADLO_SOURCE_DIR) / "docs" / u->decl.picture));
        const auto sc = scene::parse_scene_text(u->decl.example, example_path(*u), opts());
        REQUIRE(!sc.panels.empty());
        for (const auto& p : sc.panels) CHECK(p.unit == u);
        CHECK(sc.animation == u->animated);
        for (const auto& k : u->decl.keys) {
            INFO(k.name);
            CHECK(!k.type.empty());
            CHECK(!k.meaning.empty());
        }
    }
}

TEST_CASE("scene keys: explain knows every table and kind, and names the allowed topics") {
    for (const auto& t : scene::explain_topics()) {
        INFO(t);
        CHECK(!scene::explain_text(t).empty());
    }
    CHECK(scene::explain_text("").find("phase-portrait") != std::string::npos);
    try {
        scene::explain_text("phase-portrat");
        FAIL("an unknown topic was explained");
    } catch (const usage_error& e) {
        CHECK(std::string(e.what()).find("did you mean 'phase-portrait'") != std::string::npos);
    }
    const std::string md = scene::explain_markdown();
    for (const auto* u : scene::panel_units()) CHECK(md.find("### `" + u->decl.name + "`") != std::string::npos);
}
