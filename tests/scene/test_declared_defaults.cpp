// A declared default is the default used: for every kind, its example scene rendered with each
// key that declares one value as its default (number_key, integer_key, boolean_key, choice_key)
// left out, and again set to that value, gives the same bytes. Keys of the kind's sub-tables
// (a cloud, the first [[panel.curve]], an axis) are tried where the example has the table.
#include "core/error.hpp"
#include "english_scene.hpp"
#include "scene/animate.hpp"
#include "scene/keys.hpp"
#include "scene/panels/panel_unit.hpp"
#include "scene/scene.hpp"
#include "scene/toml_reader.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace kyvadlo;

namespace {

// A figure as SVG (ids renumbered as a render writes them); an animation's first and last frames
// as PNG.
std::string rendered(const std::string& text, const std::string& name) {
    const scene::scene sc = test::parse_english(text, test::example_path(name));
    if (!sc.animation) return test::figure_svg(sc);
    std::string all;
    for (const auto& f : scene::render_animation_frames(sc, {0, sc.video.frames - 1}, 1.0)) all += f;
    return all;
}

// The bytes, or the error where the scene is refused (a log axis's scale left out of a table
// that gives a range for it is refused as the linear scale is): the two must agree either way.
std::string outcome(const std::string& text, const std::string& name) {
    try {
        return rendered(text, name);
    } catch (const usage_error& e) {
        return std::string("refused: ") + e.what();
    }
}

std::string text_of(const toml::table& t) {
    std::ostringstream os;
    os << t;
    return os.str();
}

// The table of the example that `path` names: the first [[panel]], then a sub-table (the first
// of an array of tables); nullptr where the example has none.
toml::table* table_at(toml::table& root, const std::vector<std::string>& path) {
    auto* panels = root["panel"].as_array();
    if (!panels || panels->empty()) return nullptr;
    toml::table* t = panels->get(0)->as_table();
    for (const auto& p : path) {
        toml::node* n = t ? t->get(p) : nullptr;
        if (!n) return nullptr;
        if (auto* arr = n->as_array()) n = arr->empty() ? nullptr : arr->get(0);
        t = n ? n->as_table() : nullptr;
    }
    return t;
}

struct tried {
    std::string key;  // "KIND: duration", "KIND: curve.tol"
    std::string left_out, set;
};

void collect(const std::vector<scene::key_decl>& keys, const toml::table& example, const std::vector<std::string>& path,
             const std::string& kind, std::vector<tried>& out) {
    for (const auto& k : keys) {
        if (!k.keys.empty()) {
            auto sub = path;
            sub.push_back(k.name);
            toml::table copy = example;
            if (table_at(copy, sub)) collect(k.keys, example, sub, kind, out);
            continue;
        }
        if (!k.value || k.value->toml().empty()) continue;
        toml::table without = example, with = example;
        toml::table* a = table_at(without, path);
        toml::table* b = table_at(with, path);
        if (!a || !b) continue;
        a->erase(k.name);
        const toml::table parsed = toml::parse("v = " + k.value->toml());
        b->insert_or_assign(k.name, *parsed.get("v"));
        std::string name = kind + ": ";
        for (const auto& p : path) name += p + ".";
        out.push_back({name + k.name, text_of(without), text_of(with)});
    }
}

}  // namespace

TEST_CASE("declared defaults: each kind's example renders the same with a defaulted key left out and set to its declared default") {
    int compared = 0;
    std::map<std::string, int> by_kind;
    for (const auto* u : scene::panel_units()) {
        const toml::table example = toml::parse(u->decl.example);
        std::vector<tried> cases;
        collect(u->decl.keys, example, {}, u->decl.name, cases);
        for (const auto& c : cases) {
            INFO(c.key);
            INFO("left out:\n" << c.left_out << "\nset:\n" << c.set);
            // A size of markers is refused without a marker: where the example's table has
            // none, the default applies only beside another key.
            if (c.key.ends_with(".marker_size") && c.set.find("marker = ") == std::string::npos) {
                CHECK_THROWS_AS(rendered(c.set, u->decl.name), usage_error);
                continue;
            }
            CHECK(outcome(c.left_out, u->decl.name) == outcome(c.set, u->decl.name));
            ++compared;
            ++by_kind[u->decl.name];
        }
    }
    // Most kinds declare such keys; a declaration that lost its value would drop out silently.
    CHECK(compared >= 40);
    for (const char* k : {"phase-portrait", "poincare", "rig-simple", "flip-map", "time-series", "phase-point", "pendulum"}) {
        INFO(k);
        CHECK(by_kind[k] >= 1);
    }
}

TEST_CASE("declared defaults: a key's default as TOML reads back as the declared value") {
    CHECK(scene::number_key("d", "time", quantity::time, 300.0, 1e-3, 1e6, "").value->toml() == "300.0");
    CHECK(scene::number_key("d", "time", quantity::time, 300.0, 1e-3, 1e6, "").def == "300 s");
    CHECK(scene::number_key("d", "time", quantity::time, 300.0, 1e-3, 1e6, "").allowed == "1e-3 to 1e6 s");
    CHECK(scene::number_key("t", "number", quantity::plain, 1e-8, 1e-14, 1e-3, "").value->toml() == "1e-08");
    CHECK(toml::parse("v = " + scene::number_key("t", "number", quantity::plain, 0.1, 0, 1, "").value->toml())["v"].value<double>() == 0.1);
    CHECK(scene::integer_key("n", 12, 1, 1000, "").value->toml() == "12");
    CHECK(scene::boolean_key("b", false, "").value->toml() == "false");
    CHECK(scene::choice_key("c", "none", {"none", "x"}, "").value->toml() == "\"none\"");
    CHECK(scene::number_key("e", "number", quantity::plain, "required", 0, 1, "").value->toml().empty());
}

namespace {

// The example of the kind called `name`.
std::string example_of(std::string_view name) {
    for (const auto* u : scene::panel_units())
        if (u->decl.name == name) return u->decl.example;
    FAIL("no kind " << name);
    return "";
}

// `base` with the top-level table `table` ([[text]]: the first) holding `key = value`, or
// without `key`; the table is made where `base` has none.
std::string with_top_key(const std::string& base, const std::string& table, const std::string& key, const std::string* value) {
    toml::table root = toml::parse(base);
    toml::table* t = nullptr;
    if (table == "text") {
        auto* texts = root["text"].as_array();
        REQUIRE(texts);
        t = texts->get(0) ? texts->get(0)->as_table() : nullptr;
    } else {
        if (!root.contains(table)) root.insert(table, toml::table{});
        t = root[table].as_table();
    }
    REQUIRE(t);
    t->erase(key);
    if (value) t->insert_or_assign(key, *toml::parse("v = " + *value).get("v"));
    return text_of(root);
}

}  // namespace

TEST_CASE("declared defaults: the top-level tables' keys render the same left out and set to their declared default") {
    const std::string figure = example_of("time-series") + "\n[[text]]\ntext = \"a note\"\nposition = [0.5, 0.1]\n";
    const std::string driven = example_of("stroboscope");
    const std::string animation = example_of("pendulum");
    int compared = 0;
    for (const auto* t : {&scene::scene_table(), &scene::video_table(), &scene::model_table(), &scene::style_table(), &scene::text_table()}) {
        for (const auto& k : t->keys) {
            if (!k.value || k.value->toml().empty()) continue;
            const std::string value = k.value->toml();
            // A drive's keys are refused on the other models; [video] makes an animation.
            const std::string& base = t->name == "video" ? animation : k.allowed.find("only with driven") != std::string::npos ? driven : figure;
            const std::string name = t->name == "video" ? "pendulum" : &base == &driven ? "stroboscope" : "time-series";
            INFO("[" << t->name << "] " << k.name << " = " << value);
            CHECK(outcome(with_top_key(base, t->name, k.name, nullptr), name) == outcome(with_top_key(base, t->name, k.name, &value), name));
            ++compared;
        }
    }
    CHECK(compared >= 20);
}

TEST_CASE("declared defaults: the structures' own defaults are the declared ones") {
    const auto def = [](const scene::table_decl& t, const char* key) { return scene::key_of(t, key).value->toml(); };
    const scene::scene sc{};
    CHECK(def(scene::scene_table(), "dpi") == fmt::format("{}.0", sc.dpi));
    CHECK(def(scene::scene_table(), "panel_letters") == (sc.panel_letters ? "true" : "false"));
    CHECK(def(scene::scene_table(), "show_title") == (sc.show_title ? "true" : "false"));
    CHECK(def(scene::video_table(), "crf") == fmt::format("{}", sc.video.crf));
    CHECK(def(scene::video_table(), "preset") == "\"" + sc.video.preset + "\"");
    CHECK(def(scene::video_table(), "format") == "\"" + sc.video.format + "\"");
    CHECK(def(scene::video_table(), "webp") == "\"" + sc.video.webp + "\"");
    CHECK(def(scene::video_table(), "show_speed") == (sc.video.show_speed ? "true" : "false"));
    CHECK(def(scene::video_table(), "speed") == fmt::format("{}.0", sc.video.clock.speed));
}
