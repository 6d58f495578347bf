// [[text]], show_title and the video's clock keys as the parser resolves them: defaults, units,
// languages, colours and the segments in order.
#include "core/error.hpp"
#include "english_scene.hpp"
#include "scene/page_text.hpp"
#include "scene/scene.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace kyvadlo;

namespace {

scene::scene parse(const std::string& text) { return test::parse_english(text, "t.toml"); }

const char* video = "[video]\nsize = [640, 360]\nfps = 30\nduration = \"4s\"\n[[panel]]\nkind = \"pendulum\"\nstarts = [[\"30deg\", 0]]\n";

}  // namespace

TEST_CASE("page texts: a figure's texts and title") {
    const auto sc = parse(R"(
[scene]
title = { cs = "Titulek", en = "Title" }
show_title = true
style = "thesis"
[[panel]]
kind = "phase-portrait"
[[text]]
text = { cs = "poznámka", en = "a note" }
position = [0.25, 1]
anchor = "bottom-right"
[[text]]
text = "boxed"
position = [0, 0]
size = "12pt"
color = "#ff000080"
box = "blue"
)");
    CHECK(sc.show_title);
    CHECK(sc.title == "Title");
    REQUIRE(sc.texts.size() == 2);
    const auto& a = sc.texts[0];
    CHECK(a.item.markup == "a note");
    CHECK(a.item.x == 0.25);
    CHECK(a.item.y == 1);
    CHECK(a.item.anchor_x == 1);
    CHECK(a.item.anchor_y == 1);
    CHECK(a.item.size_pt == sc.style.font_size_pt);  // a figure's default: the body text
    CHECK(!a.item.c);
    CHECK(a.item.box.a == 0);
    CHECK(!a.timed);
    const auto& b = sc.texts[1];
    CHECK(b.item.anchor_x == 0.5);  // center
    CHECK(b.item.size_pt == 12);
    REQUIRE(b.item.c);
    CHECK(b.item.c->r == 1);
    CHECK(b.item.c->a == doctest::Approx(128.0 / 255));
    CHECK(b.item.box.a == 1);
    CHECK(b.item.box.b == doctest::Approx(0.68));
}

TEST_CASE("page texts: timed texts in a video, their fades and opacity") {
    const auto sc = parse(std::string(video) + R"(
[[text]]
text = "always"
position = [0.5, 0.5]
box = true
[[text]]
text = "caption"
position = [0.5, 0.9]
at = "1s"
until = "3s"
fade = ["0.5s", "1s"]
[[text]]
text = "to the end"
position = [0.5, 0.1]
fade = "0.2s"
)");
    REQUIRE(sc.texts.size() == 3);
    CHECK(sc.texts[0].item.size_pt == doctest::Approx(360.0 / 30));  // at least 1/30 of the frame's height
    CHECK(sc.texts[0].item.box.a == doctest::Approx(0.8));
    CHECK(!sc.texts[0].timed);
    const auto& c = sc.texts[1];
    CHECK(c.timed);
    CHECK(c.at == 1);
    CHECK(c.until == 3);
    CHECK(c.fade_in == 0.5);
    CHECK(c.fade_out == 1);
    CHECK(scene::text_alpha(c, 0.99) == 0);
    CHECK(scene::text_alpha(c, 1.25) == doctest::Approx(0.5));
    CHECK(scene::text_alpha(c, 1.75) == 1);
    CHECK(scene::text_alpha(c, 2.5) == doctest::Approx(0.5));
    CHECK(scene::text_alpha(c, 3) == 0);
    const auto& d = sc.texts[2];
    CHECK(d.at == 0);
    CHECK(d.until == 4);  // the video's end
    CHECK(scene::text_alpha(d, 0.1) == doctest::Approx(0.5));
}

TEST_CASE("video clock: speed, segments in order, holds, the title card") {
    const auto sc = parse(R"(
[scene]
title = { cs = "Název", en = "Name" }
[video]
size = [640, 360]
fps = 30
duration = "10s"
speed = 2
show_speed = true
title_card = "1.5s"
subtitle = { cs = "pod", en = "under" }
[[video.segment]]
hold = "500ms"
[[video.segment]]
until = "1s"
[[video.segment]]
until = "2s"
speed = 0.25
[[panel]]
kind = "pendulum"
starts = [["30deg", 0]]
)");
    const auto& vs = sc.video;
    CHECK(vs.clock.speed == 2);
    REQUIRE(vs.clock.segments.size() == 3);
    CHECK(vs.clock.segments[0].hold == 0.5);
    CHECK(vs.clock.segments[1].until == 1);
    CHECK(vs.clock.segments[1].speed == 2);  // [video] speed unless given
    CHECK(vs.clock.segments[2].speed == 0.25);
    CHECK(vs.show_speed);
    CHECK(vs.title_card == 1.5);
    CHECK(vs.subtitle == "under");
    // 0.5 s still, 1 s of motion in 0.5 s of video, 1 s in 4 s, then twice as fast: at 5.5 s, 2 + 0.5 * 2.
    CHECK(scene::sim_time(vs.clock, 5.5) == doctest::Approx(3));
}
