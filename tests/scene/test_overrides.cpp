// --set KEY=VALUE: a key set from the command line is the file's key, checked as the file's,
// and an error in it is located as "--set N".
#include "core/error.hpp"
#include "scene/scene.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

using namespace kyvadlo;

namespace {

const std::string video_scene = R"([scene]
style = "test"
title = "Fan"
[video]
size = [320, 240]
fps = 30
duration = "6s"
[[video.segment]]
until = "1s"
speed = 0.5
[[video.segment]]
until = "3s"
speed = 2
[model]
kind = "simple"
[[panel]]
kind = "pendulum"
starts = [["30deg", 0]]
title = "first"
[[panel]]
kind = "pendulum"
starts = [["60deg", 0]]
title = "second"
)";

scene::scene parsed(const std::vector<std::string>& sets, const std::string& text = video_scene) {
    scene::parse_options o;
    o.lang = "en";
    o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    o.sets = sets;
    return scene::parse_scene_text(text, "fan.toml", o);
}

std::string error_of(const std::vector<std::string>& sets) {
    try {
        parsed(sets);
    } catch (const usage_error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("--set: dotted keys replace the file's values, add absent keys and index arrays of tables from 1") {
    const auto plain = parsed({});
    const auto sc = parsed({"video.size=[1280, 720]", "video.fps = 60", "video.crf=30", "scene.title=\"Two\"", "panel.2.title='Nonlinear'",
                            "video.segment.1.speed=0.25", "style.line_width=\"2pt\""});
    CHECK(plain.video.width == 320);
    CHECK(sc.video.width == 1280);
    CHECK(sc.video.height == 720);
    CHECK(sc.width_pt == 1280);  // a frame is drawn at 1 pt = 1 px: the size set is the size drawn
    CHECK(sc.video.fps_num == 60);
    CHECK(sc.video.frames == 360);  // the file's 6 s at the rate set
    CHECK(sc.video.crf == 30);
    CHECK(sc.title == "Two");
    CHECK(sc.panels[0].title == "first");
    CHECK(sc.panels[1].title == "Nonlinear");
    CHECK(sc.style.line_width_pt == doctest::Approx(2.0));
    CHECK(plain.style.line_width_pt != doctest::Approx(2.0));
    // Later --set options win over earlier ones, as a later key would in reading order.
    CHECK(parsed({"video.fps=24", "video.fps=25"}).video.fps_num == 25);
}

TEST_CASE("--set: values are checked as in the file and located as --set N") {
    // The second --set is the bad one: it is named, not the file.
    const auto e = error_of({"video.fps=60", "video.size=[1281, 720]"});
    CHECK(e.find("--set 2: [video]: size: expected [width, height] in pixels, even") == 0);
    CHECK(error_of({"video.crf=99"}).find("--set 1: [video]: crf: 99 is out of range; allowed: 0 to 51") == 0);
    CHECK(error_of({"video.sise=[10, 10]"}).find("--set 1: [video]: unknown key 'sise' (did you mean 'size'?)") == 0);
    CHECK(error_of({"panel.1.trail=\"x\""}).find("--set 1: [[panel]] 1: trail:") == 0);
    CHECK(error_of({"video.format=\"avi\""}).find("--set 1: [video]: format: 'avi' is not allowed") == 0);
}

TEST_CASE("--set: what is not one KEY=VALUE, or indexes past the scene, is refused with the form allowed") {
    CHECK(error_of({"video.size"}).find("--set 1: 'video.size' is not KEY=VALUE") == 0);
    CHECK(error_of({"=3"}).find("--set 1: '=3' is not KEY=VALUE") == 0);
    CHECK(error_of({"scene.title=Fan"}).find("--set 1:1:13: TOML syntax error") == 0);
    CHECK(error_of({"scene.title=Fan"}).find("(--set takes KEY=VALUE") != std::string::npos);
    CHECK(error_of({"video.fps=1\nvideo.crf=3"}).find("--set 1: 'video.fps=1\\x0avideo.crf=3' holds a line break") == 0);
    CHECK(error_of({"panel.3.title=\"x\""}).find("--set 1: panel.3: the scene's [[panel]] is 2 tables: give one's index, from 1 to 2") == 0);
    CHECK(error_of({"panel.title=\"x\""}).find("--set 1: panel.title: the scene's [[panel]] is 2 tables") == 0);
    CHECK(error_of({"panel.1=\"x\""}).find("--set 1: panel.1: the scene's [[panel]] is 2 tables") == 0);
    CHECK(error_of({"video.fps.x=3"}).find("--set 1: video.fps: the scene's video.fps is a number, not a table") == 0);
    CHECK(error_of({"text.1.at=\"1s\""}).find("--set 1: text.1: the scene has no text to index") == 0);
}
