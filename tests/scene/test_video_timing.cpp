// An animation's clock and its text, frame by frame in PNG: a slowed video shows the frames of
// a faster frame rate, a hold repeats one frame, a caption changes only the frames it shows in,
// the title card covers the first frames and then is gone, and frames drawn over the cached
// background with any of these are those drawn whole.
#include "compare/image.hpp"
#include "scene/animate.hpp"
#include "scene/scene.hpp"
#include "video/yuv.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

using namespace kyvadlo;

namespace {

namespace fs = std::filesystem;

const char* base = R"(
[scene]
style = "test"
title = "Kyvadlo"
[model]
kind = "simple"
[[panel]]
kind = "pendulum"
starts = [["150deg", 0]]
trail = "0.3s"
)";

scene::scene parse(const std::string& text, const fs::path& dir, const std::string& name) {
    fs::create_directories(dir);
    const fs::path file = dir / (name + ".toml");
    std::ofstream(file) << text;
    scene::parse_options po;
    po.lang = "en";
    po.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return scene::parse_scene_file(file.string(), po);
}

// Every frame's PNG bytes, rendered as `kyvadlo render` writes a PNG sequence.
std::vector<std::string> png_frames(const std::string& video, const std::string& extra, const fs::path& dir, const std::string& name) {
    const auto sc = parse(std::string(base) + "[video]\nformat = \"png\"\nsize = [160, 90]\n" + video + extra, dir, name);
    scene::animate_request req;
    req.out_dir = (dir / "out").string();
    req.workers = 2;
    const auto rep = scene::render_animation(sc, req);
    std::vector<std::string> out;
    for (long long k = 0; k < sc.video.frames; ++k) {
        const fs::path png = fs::path(rep.path) / fmt::format("frame-{:06d}.png", k);
        std::ifstream in(png, std::ios::binary);
        REQUIRE(in);
        std::string bytes(std::size_t(fs::file_size(png)), '\0');
        in.read(bytes.data(), std::streamsize(bytes.size()));
        out.push_back(std::move(bytes));
    }
    return out;
}

// Each case in a folder of its own: ctest runs them as parallel processes.
fs::path folder(const std::string& name) { return fs::temp_directory_path() / "kyvadlo-video-timing" / name; }

}  // namespace

TEST_CASE("video timing: speed 0.5 at 30 fps gives the frames of speed 1 at 60 fps") {
    const fs::path dir = folder("speed");
    const auto slow = png_frames("fps = 30\nduration = \"1s\"\nspeed = 0.5\n", "", dir, "slow");
    const auto fast = png_frames("fps = 60\nduration = \"0.5s\"\n", "", dir, "fast");
    REQUIRE(slow.size() == 30);
    REQUIRE(fast.size() == 30);
    for (std::size_t k = 0; k < slow.size(); ++k) {
        CAPTURE(k);
        CHECK(slow[k] == fast[k]);
    }
    CHECK(slow[0] != slow[29]);  // and the pendulum moves
    fs::remove_all(dir);
}

TEST_CASE("video timing: a hold repeats one frame, and the motion goes on where it stood") {
    const fs::path dir = folder("hold");
    // 0.2 s at speed 1 (6 frames at 30 fps), a still of 0.3 s (9 frames), then speed 1 again,
    // to the same last simulation time as the unheld video (a rig's scale fits all its frames).
    const auto held = png_frames("fps = 30\nduration = \"1.3s\"\n[[video.segment]]\nuntil = \"0.2s\"\n[[video.segment]]\nhold = \"0.3s\"\n", "",
                                 dir, "held");
    const auto plain = png_frames("fps = 30\nduration = \"1s\"\n", "", dir, "plain");
    REQUIRE(held.size() == 39);
    for (std::size_t k = 0; k < 6; ++k) CHECK(held[k] == plain[k]);
    // t = 0.2 s from the end of the run (frame 6) to the start of the next (frame 15, 0.5 s).
    for (std::size_t k = 7; k <= 15; ++k) CHECK(held[k] == held[6]);
    CHECK(held[16] != held[15]);
    // After the hold, frame k shows frame k - 9 of the unheld video.
    for (std::size_t k = 15; k < 39; ++k) {
        CAPTURE(k);
        CHECK(held[k] == plain[k - 9]);
    }
    fs::remove_all(dir);
}

TEST_CASE("video timing: a caption changes only the frames between its at and until") {
    const fs::path dir = folder("caption");
    const std::string video = "fps = 30\nduration = \"1s\"\n";
    const auto without = png_frames(video, "", dir, "without");
    const auto with = png_frames(video,
                                 "[[text]]\ntext = \"<b>Caption</b>\"\nposition = [0.5, 0.9]\nanchor = \"bottom\"\nsize = \"9pt\"\n"
                                 "box = true\nat = \"0.31s\"\nuntil = \"0.69s\"\nfade = \"0.1s\"\n",
                                 dir, "with");
    REQUIRE(with.size() == 30);
    // Shown from frame 10 (0.333 s) to frame 20 (0.667 s); faded in frames 10, 11, 19 and 20.
    for (std::size_t k = 0; k < with.size(); ++k) {
        CAPTURE(k);
        if (k >= 10 && k <= 20) CHECK(with[k] != without[k]);
        else CHECK(with[k] == without[k]);
    }
    // A fading frame lies between the frame without and the one fully shown, pixel by pixel.
    const auto faded = compare::decode_image(with[10], "f.png", 72), full = compare::decode_image(with[15], "f.png", 72);
    const auto none = compare::decode_image(without[10], "f.png", 72), none15 = compare::decode_image(without[15], "f.png", 72);
    long long between = 0;
    for (int y = 70; y < 90; ++y)
        for (int x = 40; x < 120; ++x)
            if (none.at(x, y, 0) == none15.at(x, y, 0) && full.at(x, y, 0) != none15.at(x, y, 0) && faded.at(x, y, 0) != full.at(x, y, 0) &&
                faded.at(x, y, 0) != none.at(x, y, 0))
                ++between;
    CHECK(between > 20);
    fs::remove_all(dir);
}

TEST_CASE("video timing: the title card covers the first frames with the title, then is gone") {
    const fs::path dir = folder("card");
    const std::string video = "fps = 30\nduration = \"1s\"\n";
    const auto without = png_frames(video, "", dir, "nocard");
    const auto card = png_frames(video + "title_card = \"0.4s\"\nsubtitle = \"A swing\"\n", "", dir, "card");
    REQUIRE(card.size() == 30);
    for (std::size_t k = 0; k < card.size(); ++k) {
        CAPTURE(k);
        if (k < 12) CHECK(card[k] != without[k]);  // 0 to 0.367 s
        else CHECK(card[k] == without[k]);
    }
    // Frame 0: the background alone but for the title and subtitle across the middle.
    const auto f0 = compare::decode_image(card[0], "f.png", 72);
    const auto bg = compare::decode_image(without[0], "f.png", 72);
    const int r0 = f0.at(0, 0, 0), g0 = f0.at(0, 0, 1), b0 = f0.at(0, 0, 2);
    long long outside = 0, inside = 0;
    for (int y = 0; y < f0.height; ++y)
        for (int x = 0; x < f0.width; ++x) {
            const bool plain = f0.at(x, y, 0) == r0 && f0.at(x, y, 1) == g0 && f0.at(x, y, 2) == b0;
            if (plain) continue;
            if (y > 20 && y < 70) ++inside;
            else ++outside;
        }
    CHECK(outside == 0);  // the pendulum and the time label are covered
    CHECK(inside > 50);
    CHECK(bg.rgb != f0.rgb);
    fs::remove_all(dir);
}

TEST_CASE("video timing: frames with page texts and a title card drawn over the cached background are the frames drawn whole") {
    const fs::path dir = folder("cached");
    const auto sc = parse(std::string(base) +
                              "[video]\nsize = [320, 180]\nfps = 10\nduration = \"2s\"\ntitle_card = \"0.6s\"\nshow_speed = true\nspeed = 0.5\n"
                              "[[text]]\ntext = \"still\"\nposition = [0.02, 0.98]\nanchor = \"bottom-left\"\ncolor = \"red\"\n"
                              "[[text]]\ntext = \"timed\"\nposition = [0.98, 0.5]\nanchor = \"right\"\nbox = \"#ffff00c0\"\nat = \"0.5s\"\n"
                              "until = \"1.5s\"\nfade = [\"0.2s\", \"0.3s\"]\n",
                          dir, "cached");
    std::vector<long long> ks(20);
    for (std::size_t i = 0; i < ks.size(); ++i) ks[i] = static_cast<long long>(i);
    const auto whole = scene::render_animation_frames(sc, ks, 1.0);
    const auto cached = scene::render_frames(sc, 20);
    for (std::size_t i = 0; i < ks.size(); ++i) {
        CAPTURE(i);
        const auto img = compare::decode_image(whole[i], "f.png", 72);
        std::vector<std::uint8_t> bgra(std::size_t(img.width) * img.height * 4, 255);
        for (std::size_t p = 0; p < std::size_t(img.width) * img.height; ++p)
            for (int c = 0; c < 3; ++c) bgra[4 * p + std::size_t(2 - c)] = img.rgb[3 * p + std::size_t(c)];
        video::yuv_frame f;
        video::bgra_to_yuv420(bgra.data(), img.width * 4, img.width, img.height, f);
        CHECK(f.y == cached[i].y);
        CHECK(f.u == cached[i].u);
        CHECK(f.v == cached[i].v);
    }
    fs::remove_all(dir);
}
