// GIF and animated WebP read back frame by frame (libwebp's WebPAnimDecoder; libavcodec's GIF
// decoder) against the PNG frames of the same scene: lossless WebP exactly; lossy WebP and the
// dithered GIF within a stated PSNR (the worst frame above 40 dB for the GIF, 35 dB for lossy
// WebP). The same bytes for 1 and 3 workers.
#include "compare/image.hpp"
#include "core/input_file.hpp"
#include "scene/animate.hpp"
#include "scene/scene.hpp"
#include "video/rgba_writer.hpp"

#include "read_video.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include <fmt/format.h>

using namespace kyvadlo;

namespace {

namespace fs = std::filesystem;
using rgb_frame = std::vector<std::uint8_t>;  // 3 bytes a pixel

scene::scene chaos_scene(const fs::path& dir, const std::string& extra) {
    const fs::path file = dir / "fan.toml";
    std::ofstream(file) << R"(
[scene]
style = "test"
[video]
size = [200, 120]
fps = 20
duration = "1s"
)" << extra << R"(
[model]
kind = "double"
[[panel]]
kind = "double-pendulum"
starts = [["120deg", 0, "-30deg", 0], ["121deg", 0, "-30deg", 0]]
trail = "0.5s"
)";
    scene::parse_options po;
    po.style_dirs = {std::string(KYVADLO_SOURCE_DIR) + "/styles"};
    return scene::parse_scene_file(file.string(), po);
}

std::string read_bytes(const std::string& path) { return read_input_file(path, std::size_t(1) << 30, "a test's output"); }

scene::animate_report render_as(const scene::scene& sc, const fs::path& dir, const std::string& format, int workers) {
    scene::animate_request r;
    r.out_dir = (dir / fmt::format("{}-{}", format, workers)).string();
    r.workers = workers;
    r.format = format;
    return scene::render_animation(sc, r);
}

std::vector<rgb_frame> png_frames(const scene::scene& sc, const fs::path& dir) {
    const auto rep = render_as(sc, dir, "png", 2);
    std::vector<rgb_frame> out;
    for (long long k = 0; k < rep.frames; ++k)
        out.push_back(compare::load_image((fs::path(rep.path) / fmt::format("frame-{:06d}.png", k)).string(), 72).rgb);
    return out;
}

std::vector<rgb_frame> webp_frames(const std::string& path) {
    std::vector<rgb_frame> out;
    video::read_webp_frames(path, [&](const std::uint8_t* rgba, int w, int h) {
        rgb_frame f(std::size_t(w) * std::size_t(h) * 3);
        for (std::size_t i = 0; i < std::size_t(w) * std::size_t(h); ++i)
            for (int c = 0; c < 3; ++c) f[3 * i + std::size_t(c)] = rgba[4 * i + std::size_t(c)];
        out.push_back(std::move(f));
    });
    return out;
}

// libavcodec's GIF decoder composes each frame over the one before, as a player does.
std::vector<rgb_frame> gif_frames(const std::string& path) {
    std::vector<rgb_frame> out;
    test::read_video(path, [&](const AVFrame& fr) {
        rgb_frame f(std::size_t(fr.width) * std::size_t(fr.height) * 3);
        const auto fmt = AVPixelFormat(fr.format);
        for (int y = 0; y < fr.height; ++y)
            for (int x = 0; x < fr.width; ++x) {
                std::uint8_t* d = &f[3 * (std::size_t(y) * std::size_t(fr.width) + std::size_t(x))];
                if (fmt == AV_PIX_FMT_PAL8) {
                    const std::uint32_t c = reinterpret_cast<const std::uint32_t*>(fr.data[1])[fr.data[0][y * fr.linesize[0] + x]];
                    d[0] = std::uint8_t(c >> 16), d[1] = std::uint8_t(c >> 8), d[2] = std::uint8_t(c);
                } else {
                    REQUIRE_MESSAGE(fmt == AV_PIX_FMT_BGRA, "GIF decoded as ", av_get_pix_fmt_name(fmt));
                    const std::uint8_t* s = fr.data[0] + y * fr.linesize[0] + 4 * x;
                    d[0] = s[2], d[1] = s[1], d[2] = s[0];
                }
            }
        out.push_back(std::move(f));
    });
    return out;
}

// Peak signal-to-noise ratio of one frame against another, dB (infinite when equal).
double psnr(const rgb_frame& a, const rgb_frame& b) {
    double se = 0;
    for (std::size_t i = 0; i < a.size(); ++i) se += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
    return se == 0 ? double(INFINITY) : 10 * std::log10(255.0 * 255.0 * double(a.size()) / se);
}

double worst_psnr(const std::vector<rgb_frame>& got, const std::vector<rgb_frame>& want) {
    double worst = double(INFINITY);
    for (std::size_t k = 0; k < want.size(); ++k) worst = std::min(worst, psnr(got[k], want[k]));
    return worst;
}

// Renders `format` with 1 and with 3 workers: the same bytes; returns the first's decoded frames.
std::vector<rgb_frame> decoded_once(const scene::scene& sc, const fs::path& dir, const std::string& format,
                                    std::vector<rgb_frame> (*decode)(const std::string&)) {
    const auto one = render_as(sc, dir, format, 1), three = render_as(sc, dir, format, 3);
    CHECK(read_bytes(one.path) == read_bytes(three.path));
    return decode(one.path);
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

}  // namespace

TEST_CASE("video: lossless WebP and GIF decode back to the PNG frames, the same bytes for any worker count") {
    const fs::path dir = fresh_dir("kyvadlo-image-animation-test");
    const auto sc = chaos_scene(dir, "");
    const auto want = png_frames(sc, dir);
    REQUIRE(want.size() == 20);

    const auto webp = decoded_once(sc, dir, "webp", webp_frames);
    REQUIRE(webp.size() == want.size());
    for (std::size_t k = 0; k < want.size(); ++k) CHECK_MESSAGE(webp[k] == want[k], "frame ", k);  // exact

    const auto gif = decoded_once(sc, dir, "gif", gif_frames);
    REQUIRE(gif.size() == want.size());
    const double g = worst_psnr(gif, want);
    MESSAGE("GIF: worst frame's PSNR ", g, " dB against the PNG frames");
    CHECK(g > 40);  // 255 dithered colours: the error is the dithering's noise at antialiased edges
    fs::remove_all(dir);
}

TEST_CASE("video: lossy WebP decodes back to the PNG frames within 35 dB PSNR") {
    const fs::path dir = fresh_dir("kyvadlo-lossy-webp-test");
    const auto sc = chaos_scene(dir, "webp = \"lossy\"\n");
    const auto want = png_frames(sc, dir);
    const auto got = decoded_once(sc, dir, "webp", webp_frames);
    REQUIRE(got.size() == want.size());
    const double p = worst_psnr(got, want);
    MESSAGE("lossy WebP: worst frame's PSNR ", p, " dB against the PNG frames");
    CHECK(p > 35);
    CHECK(std::isfinite(p));  // lossy indeed
    fs::remove_all(dir);
}

TEST_CASE("video: frame starts are the exact frame times rounded") {
    CHECK(video::frame_start(0, 30, 1, 1000) == 0);
    CHECK(video::frame_start(1, 30, 1, 1000) == 33);
    CHECK(video::frame_start(2, 30, 1, 1000) == 67);
    CHECK(video::frame_start(30, 30, 1, 1000) == 1000);
    CHECK(video::frame_start(3, 30000, 1001, 100) == 10);  // 3 * 1001 / 300 = 10.01 cs
    CHECK(video::frame_start(1, 24, 1, 100) == 4);          // 4.17 cs
}
