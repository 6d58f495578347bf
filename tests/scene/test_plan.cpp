// render --plan: the video-time map against the clock it describes (sim_time), the frames, the
// estimate's arithmetic, and the warnings.
#include "scene/plan.hpp"
#include "scene/scene.hpp"
#include "scene/timeline.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace kyvadlo;

namespace {

scene::scene parsed(const std::string& video, const std::string& texts = "") {
    scene::parse_options o;
    o.lang = "en";
    o.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return scene::parse_scene_text("[scene]\nstyle = \"test\"\ntitle = \"T\"\n[video]\n" + video +
                                       "\n[model]\nkind = \"simple\"\n[[panel]]\nkind = \"pendulum\"\nstarts = [[\"30deg\", 0]]\n" + texts,
                                   "plan.toml", o);
}

}  // namespace

TEST_CASE("plan: each stretch's video and simulation interval, as the clock maps them") {
    const auto sc = parsed("size = [1920, 1080]\nfps = 30\nduration = \"10s\"\ntitle_card = \"2s\"\n"
                           "[[video.segment]]\nhold = \"2s\"\n[[video.segment]]\nuntil = \"1s\"\nspeed = 0.25\n"
                           "[[video.segment]]\nuntil = \"5s\"\nspeed = 2\n");
    const auto p = scene::plan_of(sc, "");
    CHECK(p.frames == 300);
    CHECK(p.duration == doctest::Approx(10));
    CHECK(p.title_card == doctest::Approx(2));
    CHECK(p.title_fade == doctest::Approx(0.5));
    REQUIRE(p.rows.size() == 4);
    // hold 0-2 s; 1 s of simulation at 0.25: 4 s of video; 4 s at 2: 2 s of video; then speed 1.
    const double want[4][5] = {{0, 2, 0, 0, 0}, {2, 6, 0, 1, 0.25}, {6, 8, 1, 5, 2}, {8, 10, 5, 7, 1}};
    for (std::size_t i = 0; i < 4; ++i) {
        CAPTURE(i);
        CHECK(p.rows[i].video_from == doctest::Approx(want[i][0]));
        CHECK(p.rows[i].video_to == doctest::Approx(want[i][1]));
        CHECK(p.rows[i].sim_from == doctest::Approx(want[i][2]));
        CHECK(p.rows[i].sim_to == doctest::Approx(want[i][3]));
        CHECK(p.rows[i].speed == doctest::Approx(want[i][4]));
        // The map is the clock's: its ends are sim_time at the video interval's ends.
        CHECK(p.rows[i].sim_to == doctest::Approx(scene::sim_time(sc.video.clock, p.rows[i].video_to - 1e-12)));
    }
    CHECK(p.warnings.empty());
    const auto text = scene::format_plan(sc, p);
    CHECK(text.find("300 frames") != std::string::npos);
    CHECK(text.find("title card (fades out from 1.500 s)") != std::string::npos);
    CHECK(text.find("   2.000 - 6.000         0.000 - 1.000      0.25x  [[video.segment]] 2\n") != std::string::npos);
}

TEST_CASE("plan: the estimate scales with pixels and frames from the measured rates and peaks") {
    const auto hd = scene::plan_of(parsed("size = [1920, 1080]\nfps = 60\nduration = \"3s\"\n"), "");
    // 180 frames at the measured 100.1 to 200.6 frames/s of 1080p.
    CHECK(hd.estimate.seconds_low == doctest::Approx(180 / 200.6));
    CHECK(hd.estimate.seconds_high == doctest::Approx(180 / 100.1));
    CHECK(hd.estimate.peak_mb == doctest::Approx(337));  // the largest 1080p peak measured
    const auto uhd = scene::plan_of(parsed("size = [3840, 2160]\nfps = 60\nduration = \"3s\"\n"), "");
    CHECK(uhd.estimate.peak_mb == doctest::Approx(1016));
    CHECK(uhd.estimate.seconds_high == doctest::Approx(4 * hd.estimate.seconds_high));
    const auto draft = scene::plan_of(parsed("size = [1920, 1080]\nfps = 60\nduration = \"3s\"\n"), "draft");
    CHECK(draft.estimate.seconds_high == doctest::Approx(180 / 175.4));
    CHECK(hd.estimate.measured_preset);
    CHECK_FALSE(scene::plan_of(parsed("size = [640, 360]\npreset = \"slow\"\n"), "").estimate.measured_preset);
}

TEST_CASE("plan: warnings for an until never reached, a text in a hold or under the title card") {
    const auto cut = scene::plan_of(parsed("duration = \"4s\"\n[[video.segment]]\nuntil = \"10s\"\nspeed = 2\n"), "");
    REQUIRE(cut.warnings.size() == 1);
    CHECK(cut.warnings[0] == "[[video.segment]] 1: until = 10 s is never reached: the video ends at 4 s, at 8 s of simulation (a longer "
                             "duration or a higher speed reaches it)");
    REQUIRE(cut.rows.size() == 1);
    CHECK(cut.rows[0].video_to == doctest::Approx(4));
    CHECK(cut.rows[0].sim_to == doctest::Approx(8));
    const auto held = scene::plan_of(parsed("duration = \"6s\"\ntitle_card = \"1s\"\n[[video.segment]]\nhold = \"2s\"\n",
                                            "[[text]]\ntext = \"a\"\nposition = [0.5, 0.5]\nat = \"1.5s\"\n"
                                            "[[text]]\ntext = \"b\"\nposition = [0.5, 0.5]\nat = \"0.5s\"\nuntil = \"3s\"\n"
                                            "[[text]]\ntext = \"c\"\nposition = [0.5, 0.5]\nat = \"2.5s\"\n"),
                                     "");
    REQUIRE(held.texts.size() == 3);
    CHECK(held.texts[0].until == doctest::Approx(6));
    REQUIRE(held.warnings.size() == 3);
    CHECK(held.warnings[0] == "[[text]] 1: at = 1.5 s starts in the hold of [[video.segment]] 1 (0 to 2 s of video)");
    CHECK(held.warnings[1] == "[[text]] 2: at = 0.5 s starts in the hold of [[video.segment]] 1 (0 to 2 s of video)");
    CHECK(held.warnings[2] == "[[text]] 2: at = 0.5 s starts under the title card (0 to 1 s), which covers it");
}
