// Scene files: every way to be wrong gets one message with file:line:column, the key and what
// is allowed; good scenes resolve units, languages and styles.
#include "core/error.hpp"
#include "scene/scene.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

using namespace kyvadlo;

namespace {

std::string write_scene(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / ("kyvadlo-test-" + name + ".toml");
    std::ofstream(path) << text;
    return path.string();
}

scene::parse_options opts(std::string lang = "cs") {
    scene::parse_options o;
    o.lang = std::move(lang);
    o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return o;
}

// The error message for a scene, or "" if it parsed.
std::string error_of(const std::string& name, const std::string& text) {
    const std::string path = write_scene(name, text);
    try {
        scene::parse_scene_file(path, opts());
    } catch (const usage_error& e) {
        std::filesystem::remove(path);
        return e.what();
    }
    std::filesystem::remove(path);
    return "";
}

const std::string good_panel = "[[panel]]\nkind = \"phase-portrait\"\n";

}  // namespace

TEST_CASE("scene: a good scene resolves units, languages and the style") {
    const std::string path = write_scene("good", R"(
[scene]
title = { cs = "Vrstevnice", en = "Level curves" }
size = ["15cm", "90mm"]
dpi = "150dpi"
formats = ["png", "pdf"]
[model]
kind = "simple"
l = "50cm"
[style]
line_width = "1.2pt"
[[panel]]
kind = "phase-portrait"
x = { range = ["-3pi", "3pi"], ticks = "pi", label = { cs = "úhel", en = "angle" } }
levels = [1, 2]
)");
    const auto cs = scene::parse_scene_file(path, opts("cs"));
    CHECK(cs.title == "Vrstevnice");
    CHECK(cs.width_pt == doctest::Approx(15 / 2.54 * 72));
    CHECK(cs.height_pt == doctest::Approx(90 / 25.4 * 72));
    CHECK(cs.dpi == 150);
    CHECK(cs.formats.size() == 2);
    CHECK(cs.model.l == doctest::Approx(0.5));
    CHECK(cs.style.font_family == "CMU Serif");
    CHECK(cs.style.line_width_pt == doctest::Approx(1.2));
    REQUIRE(cs.panels.size() == 1);
    CHECK(cs.panels[0].x.min == doctest::Approx(-3 * std::numbers::pi));
    CHECK(cs.panels[0].x.label == "úhel");
    const auto en = scene::parse_scene_file(path, opts("en"));
    CHECK(en.title == "Level curves");
    CHECK(en.panels[0].x.label == "angle");
    std::filesystem::remove(path);
}

TEST_CASE("scene: errors name file:line:column, the key and what is allowed") {
    SUBCASE("syntax") {
        const auto e = error_of("syntax", "[scene]\ntitle = \"unterminated\n");
        CHECK(e.find(".toml:2:") != std::string::npos);
        CHECK(e.find("TOML syntax error") != std::string::npos);
    }
    SUBCASE("unknown key with a suggestion") {
        const auto e = error_of("unknown", good_panel + "levls = [1]\n");
        CHECK(e.find(".toml:3:1") != std::string::npos);
        CHECK(e.find("unknown key 'levls'") != std::string::npos);
        CHECK(e.find("did you mean 'levels'") != std::string::npos);
    }
    SUBCASE("unknown table key") {
        const auto e = error_of("unknown-top", "[scene]\nsize = [\"15cm\", \"9cm\"]\n[modle]\nkind = \"simple\"\n" + good_panel);
        CHECK(e.find("did you mean 'model'") != std::string::npos);
    }
    SUBCASE("wrong type") {
        const auto e = error_of("type", good_panel + "arrows = \"many\"\n");
        CHECK(e.find(".toml:3:") != std::string::npos);
        CHECK(e.find("expected an integer") != std::string::npos);
    }
    SUBCASE("out of range") {
        const auto e = error_of("range", "[model]\nl = \"-1m\"\n" + good_panel);
        CHECK(e.find(".toml:2:") != std::string::npos);
        CHECK(e.find("out of range") != std::string::npos);
    }
    SUBCASE("bad unit") {
        const auto e = error_of("unit", "[model]\nl = \"3 parsecs\"\n" + good_panel);
        CHECK(e.find("unknown unit 'parsecs'") != std::string::npos);
        CHECK(e.find("cm") != std::string::npos);
    }
    SUBCASE("unknown panel kind") {
        const auto e = error_of("kind", "[[panel]]\nkind = \"phase-portrayt\"\n");
        CHECK(e.find("did you mean 'phase-portrait'") != std::string::npos);
    }
    SUBCASE("missing style") {
        const auto e = error_of("style", "[scene]\nstyle = \"thesys\"\n" + good_panel);
        CHECK(e.find("style 'thesys' not found") != std::string::npos);
        CHECK(e.find("did you mean 'thesis'") != std::string::npos);
    }
    SUBCASE("bad markup") {
        const auto e = error_of("markup", good_panel + "title = \"<i>φ\"\n");
        CHECK(e.find("bad text markup") != std::string::npos);
    }
    SUBCASE("missing language") {
        const auto e = error_of("lang", good_panel + "title = { en = \"only English\" }\n");
        CHECK(e.find("no text for the language 'cs'") != std::string::npos);
    }
    SUBCASE("absurd size") {
        const auto e = error_of("size", "[scene]\nsize = [\"100000cm\", \"9cm\"]\n" + good_panel);
        CHECK(e.find("size") != std::string::npos);
        const auto px = error_of("pixels", "[scene]\nsize = [\"200cm\", \"200cm\"]\ndpi = 2400\n" + good_panel);
        CHECK(px.find("pixels") != std::string::npos);
    }
    SUBCASE("a name that would write outside the output folder") {
        const auto e = error_of("name", "[scene]\nname = \"../evil\"\n" + good_panel);
        CHECK(e.find("plain file name") != std::string::npos);
    }
    SUBCASE("no panels") {
        const auto e = error_of("nopanel", "[scene]\ntitle = \"x\"\n");
        CHECK(e.find("at least one [[panel]]") != std::string::npos);
    }
    SUBCASE("a panel that does not fit the model") {
        const auto e = error_of("fit", "[model]\nkind = \"double\"\n[[panel]]\nkind = \"period-curves\"\n");
        CHECK(e.find("simple model") != std::string::npos);
    }
    SUBCASE("missing file") {
        CHECK_THROWS_AS(scene::parse_scene_file("/nonexistent/scene.toml", opts()), usage_error);
    }
}

TEST_CASE("scene: every ready scene parses in both languages") {
    int n = 0;
    for (const auto& gallery : std::filesystem::directory_iterator(std::string(KYVADLO_SOURCE_DIR) + "/scenes"))
        for (const auto& e : std::filesystem::directory_iterator(gallery.path())) {
            if (e.path().extension() != ".toml") continue;  // a scene's data files (scenes/examples/data/)
            CAPTURE(e.path().string());
            CHECK_NOTHROW(scene::parse_scene_file(e.path().string(), opts("cs")));
            CHECK_NOTHROW(scene::parse_scene_file(e.path().string(), opts("en")));
            ++n;
        }
    CHECK(n >= 14);
}

TEST_CASE("scene: a phase point's start off the axes is a warning with the degrees it may mean") {
    const auto sc = scene::parse_scene_text("[video]\nduration = \"1s\"\n[[panel]]\nkind = \"phase-point\"\nstarts = [[170, 0], [1, 0]]\n",
                                            "w.toml", opts());
    REQUIRE(sc.panels.size() == 1);
    REQUIRE(sc.panels[0].warnings.size() == 1);
    CHECK(sc.panels[0].warnings[0] ==
          "w.toml:5:11: [[panel]] 1: starts: the start [170, 0] lies outside the axes (φ from -3.5 to 3.5 rad, v from -9.391 to "
          "9.391 rad/s); a bare number is rad or rad/s; did you mean 170deg?");
}
