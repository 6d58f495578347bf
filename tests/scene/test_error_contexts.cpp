// A mistake inside an array of tables names the table by its header and index, as
// "[[panel]] 2" names a panel: "[[panel]] 2, [[panel.curve]] 2", "[[video.segment]] 3", so that
// a scene with five curves says which one is wrong.
#include "core/error.hpp"
#include "english_scene.hpp"
#include "scene/toml_reader.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace kyvadlo;

namespace {

std::string error_of(const std::string& text) {
    try {
        test::parse_english(text, "ctx.toml");
    } catch (const usage_error& e) {
        return e.what();
    }
    return "";
}

// A first panel, so that the tables below are in the second.
const std::string first = "[[panel]]\nkind = \"phase-portrait\"\nposition = [0, 0, 0.5, 1]\nlevels = [1]\n";  // lines 1-4

}  // namespace

TEST_CASE("error contexts: a bad key in the second curve of the second panel names both indexes") {
    const std::string series = first +
                               "[[panel]]\nkind = \"time-series\"\nposition = [0.5, 0, 0.5, 1]\nx = { range = [\"0s\", \"5s\"] }\n"  // 5-8
                               "[[panel.curve]]\nstart = [\"30deg\", 0]\n"                                                     // 9-10
                               "[[panel.curve]]\nstart = [\"40deg\", 0]\n";                                                    // 11-12
    CHECK(error_of(series + "colr = \"red\"\n") ==
          "ctx.toml:13:1: [[panel]] 2, [[panel.curve]] 2: unknown key 'colr' (did you mean 'color'?); allowed: "
          "quantity, start, model, method, tol, step, label, color, dash, width");
    // A value's error as well as a key's.
    CHECK(error_of(series + "quantity = \"gamma\"\n")
              .starts_with("ctx.toml:13:12: [[panel]] 2, [[panel.curve]] 2: quantity: 'gamma' is the lower arm's"));
    // The first curve is the first.
    CHECK(error_of(first + "[[panel]]\nkind = \"time-series\"\nposition = [0.5, 0, 0.5, 1]\n[[panel.curve]]\nstart = [1, 0]\nwidht = 2\n")
              .starts_with("ctx.toml:10:1: [[panel]] 2, [[panel.curve]] 1: unknown key 'widht' (did you mean 'width'?)"));
}

TEST_CASE("error contexts: a bad key in the third [[video.segment]] names it") {
    const std::string video = "[video]\nsize = [160, 90]\nduration = \"6s\"\n"  // 1-3
                              "[[video.segment]]\nuntil = \"1s\"\n"               // 4-5
                              "[[video.segment]]\nhold = \"1s\"\n"                // 6-7
                              "[[video.segment]]\nuntil = \"3s\"\nspede = 2\n"    // 8-10
                              "[[panel]]\nkind = \"pendulum\"\nstarts = [[\"30deg\", 0]]\n";
    CHECK(error_of(video).starts_with("ctx.toml:10:1: [[video.segment]] 3: unknown key 'spede' (did you mean 'speed'?); allowed: "));
}

TEST_CASE("error contexts: a bad key in the second annotation names it") {
    const std::string portrait = first + "[[panel.annotation]]\nkind = \"text\"\ntext = \"a\"\nat = [0, 0]\n"  // 5-8
                                         "[[panel.annotation]]\nkind = \"line\"\nx = 1\ncolour = \"red\"\n";   // 9-12
    CHECK(error_of(portrait).starts_with("ctx.toml:12:1: [[panel]] 1, [[panel.annotation]] 2: unknown key 'colour' (did you mean 'color'?)"));
    // In the second panel, the panel's index too.
    CHECK(error_of(first + "[[panel]]\nkind = \"phase-portrait\"\nposition = [0.5, 0, 0.5, 1]\nlevels = [1]\n"
                           "[[panel.annotation]]\nkind = \"text\"\ntext = \"a\"\n")
              .starts_with("ctx.toml:9:1: [[panel]] 2, [[panel.annotation]] 1: at: a text annotation needs at = [x, y]"));
}

TEST_CASE("error contexts: a bad key in the second trajectory names it") {
    const std::string portrait = "[[panel]]\nkind = \"phase-portrait\"\ncurves = \"trajectories\"\n"  // 1-3
                                 "[[panel.trajectory]]\nstart = [1, 0]\n"                               // 4-5
                                 "[[panel.trajectory]]\nstart = [2, 0]\nduraton = 3\n";                 // 6-8
    CHECK(error_of(portrait).starts_with("ctx.toml:8:1: [[panel]] 1, [[panel.trajectory]] 2: unknown key 'duraton' (did you mean 'duration'?)"));
    CHECK(error_of("[[panel]]\nkind = \"phase-portrait\"\ncurves = \"trajectories\"\n[[panel.trajectory]]\nstart = [1, 0]\n"
                   "[[panel.trajectory]]\nlabel = \"b\"\n")
              .starts_with("ctx.toml:6:1: [[panel]] 1, [[panel.trajectory]] 2: start: a trajectory needs start = [phi0, dphi0]"));
}

TEST_CASE("error contexts: element readers are named by header and index wherever they are") {
    const toml::table t = scene::parse_toml_text("a = 1\n", "t.toml");
    const auto named = [&](const std::string& parent, const char* key, std::size_t index) {
        return scene::table_reader(t, "t.toml", parent, {"a"}, "en").element(key, t, index, {"a"}).context();
    };
    CHECK(named(std::string(scene::top_level_context), "panel", 4) == "[[panel]] 4");
    CHECK(named("[video]", "segment", 3) == "[[video.segment]] 3");
    CHECK(named("[video].x", "y", 2) == "[[video.x.y]] 2");
    CHECK(named("[[panel]] 12", "curve", 5) == "[[panel]] 12, [[panel.curve]] 5");
    CHECK(named("[[panel]] 2.x", "y", 1) == "[[panel]] 2.x, [[panel.x.y]] 1");
    CHECK(named("[[panel]] 1, [[panel.curve]] 2", "z", 3) == "[[panel]] 1, [[panel.curve]] 2, [[panel.curve.z]] 3");
}
