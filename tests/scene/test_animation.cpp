// An animation read back: every frame there, the same frames for 1 and 2 workers, and the bob
// where the exact solution puts it (within 1.5 px) in the decoded frames.
#include "compare/image.hpp"
#include "scene/animate.hpp"
#include "scene/scene.hpp"
#include "sim/exact_simple.hpp"
#include "sim/simulate.hpp"

#include "../video/read_video.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

using namespace kyvadlo;

namespace {

namespace fs = std::filesystem;

// The chroma (Cb) plane of every decoded frame, with its size.
struct decoded_video {
    int cw = 0, ch = 0;
    std::vector<std::vector<std::uint8_t>> cb;
};

decoded_video decode(const std::string& path) {
    decoded_video d;
    test::read_video(path, [&](const AVFrame& fr) {
        d.cw = fr.width / 2;
        d.ch = fr.height / 2;
        std::vector<std::uint8_t> plane(std::size_t(d.cw) * d.ch);
        for (int y = 0; y < d.ch; ++y)
            for (int x = 0; x < d.cw; ++x) plane[std::size_t(y) * d.cw + x] = fr.data[1][y * fr.linesize[1] + x];
        d.cb.push_back(std::move(plane));
    });
    return d;
}

scene::scene test_scene(const fs::path& dir) {
    const fs::path file = dir / "bob.toml";
    std::ofstream(file) << R"(
[scene]
style = "test"
[video]
size = [480, 360]
fps = 20
duration = "2s"
crf = 12
[model]
kind = "simple"
[[panel]]
kind = "pendulum"
starts = [["100deg", 0]]
trail = "0s"
)";
    scene::parse_options po;
    po.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return scene::parse_scene_file(file.string(), po);
}

}  // namespace

TEST_CASE("animation: frames, workers, and the bob where the exact solution puts it") {
    const fs::path dir = fs::temp_directory_path() / "kyvadlo-anim-test";
    fs::create_directories(dir);
    const auto sc = test_scene(dir);
    scene::animate_request one;
    one.out_dir = (dir / "one").string();
    one.workers = 1;
    scene::animate_request two = one;
    two.out_dir = (dir / "two").string();
    two.workers = 2;
    const auto r1 = scene::render_animation(sc, one);
    const auto r2 = scene::render_animation(sc, two);
    CHECK(r1.frames == 40);
    const auto a = decode(r1.path), b = decode(r2.path);
    REQUIRE(a.cb.size() == 40);
    CHECK(a.cb == b.cb);  // identical decoded frames whatever the worker count

    // The blue bob is where Cb is high. Its centroid (in full-resolution pixels) against the
    // exact angle: bob = pivot + s (sin phi, cos phi), y down; pivot and scale fitted by least
    // squares over all frames, the residuals must stay under 1.5 px.
    const sim::simple_exact ex(sc.model.g / sc.model.l, 100 * 3.14159265358979 / 180, 0.0);
    std::vector<std::array<double, 4>> rows;  // x, y, sin, cos
    for (std::size_t k = 0; k < a.cb.size(); ++k) {
        double sx = 0, sy = 0, n = 0;
        for (int y = 0; y < a.ch; ++y)
            for (int x = 0; x < a.cw; ++x)
                if (a.cb[k][std::size_t(y) * a.cw + x] > 190) {
                    sx += 2 * x + 1;
                    sy += 2 * y + 1;
                    n += 1;
                }
        REQUIRE(n > 10);
        const double phi = ex.at(double(k) / 20.0)[0];
        rows.push_back({sx / n, sy / n, std::sin(phi), std::cos(phi)});
    }
    // Normal equations for (px, py, s): x = px + s sin, y = py + s cos.
    double m[3][3] = {{0}}, v[3] = {0};
    for (const auto& r : rows) {
        const double ex_row[2][3] = {{1, 0, r[2]}, {0, 1, r[3]}};
        const double rhs[2] = {r[0], r[1]};
        for (int e = 0; e < 2; ++e)
            for (int i = 0; i < 3; ++i) {
                v[i] += ex_row[e][i] * rhs[e];
                for (int j = 0; j < 3; ++j) m[i][j] += ex_row[e][i] * ex_row[e][j];
            }
    }
    // Solve the 3x3 system by Cramer's rule.
    auto det3 = [](double q[3][3]) {
        return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) - q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
               q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
    };
    double sol[3];
    const double d = det3(m);
    for (int c = 0; c < 3; ++c) {
        double q[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) q[i][j] = j == c ? v[i] : m[i][j];
        sol[c] = det3(q) / d;
    }
    double worst = 0;
    for (const auto& r : rows) worst = std::max(worst, std::hypot(r[0] - (sol[0] + sol[2] * r[2]), r[1] - (sol[1] + sol[2] * r[3])));
    MESSAGE("pivot (", sol[0], ", ", sol[1], ") px, rod ", sol[2], " px, largest bob position error ", worst, " px");
    CHECK(sol[2] > 100);  // the rod is drawn at its scale (about 360 / 2.24 px)
    CHECK(worst < 1.5);
    fs::remove_all(dir);
}

TEST_CASE("animation: frames drawn over the cached background, restored and converted where they move, have the pixels of frames drawn whole") {
    scene::parse_options po;
    po.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    const fs::path dir = fs::temp_directory_path() / "kyvadlo-cached-background";
    fs::create_directories(dir);
    // Every teaching scene, every one of 12 frames: restoring only the tiles the last frame drew
    // on and converting only where frames differ from the background must leave nothing behind.
    // The phase flow also at its own size, where its cloud spans many 32-pixel tiles.
    const std::pair<const char*, int> cases[] = {{"01-large-amplitude", 320}, {"02-linear-vs-nonlinear", 320}, {"03-damped", 320},
                                                 {"04-double-trails", 320},   {"05-chaos-fan", 320},           {"06-phase-flow", 320},
                                                 {"06-phase-flow", 1280},     {"07-period-error", 320},        {"08-normal-modes", 320},
                                                 {"09-route-to-chaos", 320}};
    for (const auto& [name, width] : cases) {
        CAPTURE(name);
        CAPTURE(width);
        scene::scene sc = scene::parse_scene_file(std::string(KYVADLO_SOURCE_DIR) + "/scenes/teaching/" + name + ".toml", po);
        sc.video.width = width;
        sc.video.height = width * 9 / 16;
        sc.width_pt = sc.video.width;
        sc.height_pt = sc.video.height;
        sc.video.frames = 12;
        std::vector<long long> ks(12);
        for (std::size_t i = 0; i < ks.size(); ++i) ks[i] = static_cast<long long>(i);
        const auto cached = scene::render_animation_frames(sc, ks, 1.0);
        const auto video_frames = scene::render_frames(sc, 12);
        for (std::size_t i = 0; i < ks.size(); ++i) {
            const fs::path png = dir / fmt::format("{}-{}.png", name, i);
            std::ofstream(png, std::ios::binary) << cached[i];
            const auto img = compare::load_image(png.string(), 72);
            REQUIRE(img.width == width);
            std::vector<std::uint8_t> bgra(std::size_t(img.width) * img.height * 4, 255);
            for (std::size_t p = 0; p < std::size_t(img.width) * img.height; ++p)
                for (int c = 0; c < 3; ++c) bgra[4 * p + std::size_t(2 - c)] = img.rgb[3 * p + std::size_t(c)];
            video::yuv_frame whole;
            video::bgra_to_yuv420(bgra.data(), img.width * 4, img.width, img.height, whole);
            const auto& f = video_frames[i];
            CHECK(whole.y == f.y);
            CHECK(whole.u == f.u);
            CHECK(whole.v == f.v);
        }
    }
    fs::remove_all(dir);
}
