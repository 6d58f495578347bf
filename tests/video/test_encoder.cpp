// The video stage, read back with libavformat and libavcodec: exact frame count and duration,
// codec, pixel format, BT.709 tags and levels; no file is left behind by an aborted encode.
#include "core/error.hpp"
#include "video/encoder.hpp"

#include "read_video.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

using namespace kyvadlo;

namespace {

// BGRA frame: a white background and a black square at column x0.
std::vector<std::uint8_t> frame_bytes(int w, int h, int x0) {
    std::vector<std::uint8_t> b(std::size_t(w) * h * 4, 255);
    for (int y = h / 4; y < 3 * h / 4; ++y)
        for (int x = x0; x < x0 + w / 4 && x < w; ++x)
            for (int c = 0; c < 3; ++c) b[(std::size_t(y) * w + x) * 4 + c] = 0;
    return b;
}

struct decoded {
    int frames = 0, width = 0, height = 0;
    double duration = 0;
    std::string codec;
    AVPixelFormat pix = AV_PIX_FMT_NONE;
    AVColorSpace space = AVCOL_SPC_UNSPECIFIED;
    AVColorPrimaries primaries = AVCOL_PRI_UNSPECIFIED;
    int first_luma_corner = -1, first_luma_square = -1;
};

decoded read_back(const std::string& path) {
    decoded d;
    const auto info = test::read_video(path, [&](const AVFrame& fr) {
        if (d.frames == 0) {
            d.pix = AVPixelFormat(fr.format);
            d.first_luma_corner = fr.data[0][0];
            d.first_luma_square = fr.data[0][(fr.height / 2) * fr.linesize[0] + fr.width / 8];
        }
        ++d.frames;
    });
    d.duration = info.duration;
    d.codec = info.codec;
    d.width = info.width;
    d.height = info.height;
    d.space = info.space;
    d.primaries = info.primaries;
    return d;
}

}  // namespace

TEST_CASE("video: an MP4 has every frame, the exact duration, and BT.709 yuv420p") {
    const auto path = (std::filesystem::temp_directory_path() / "kyvadlo-test.mp4").string();
    const int w = 96, h = 64, n = 45;
    video::encoder_options o;
    o.width = w;
    o.height = h;
    o.fps_num = 30000;
    o.fps_den = 1001;  // NTSC's exact rational rate
    {
        video::encoder enc(path, o);
        video::yuv_frame f;
        for (int k = 0; k < n; ++k) {
            const auto b = frame_bytes(w, h, k % (3 * w / 4));
            video::bgra_to_yuv420(b.data(), w * 4, w, h, f);
            // Lent, not copied: it comes back as it went, in the same memory.
            const video::yuv_frame before = f;
            const std::uint8_t* at = f.y.data();
            enc.write(f);
            CHECK(f.y.data() == at);
            CHECK((f.y == before.y && f.u == before.u && f.v == before.v));
        }
        enc.finish();
    }
    const auto d = read_back(path);
    CHECK(d.frames == n);
    CHECK(d.duration == doctest::Approx(n * 1001.0 / 30000.0).epsilon(1e-9));
    CHECK(d.codec == "h264");
    CHECK(d.width == w);
    CHECK(d.height == h);
    CHECK(d.pix == AV_PIX_FMT_YUV420P);
    CHECK(d.space == AVCOL_SPC_BT709);
    CHECK(d.primaries == AVCOL_PRI_BT709);
    // Limited range: white is near 235, black near 16 (after lossy coding, within a few levels).
    CHECK(std::abs(d.first_luma_corner - 235) <= 3);
    CHECK(std::abs(d.first_luma_square - 16) <= 4);
    // +faststart: the moov box comes before mdat.
    std::ifstream in(path, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), long(head.size()));
    CHECK(head.find("moov") < head.find("mdat"));
    std::filesystem::remove(path);
}

TEST_CASE("video: WebM (VP9) reads back with every frame") {
    const auto path = (std::filesystem::temp_directory_path() / "kyvadlo-test.webm").string();
    video::encoder_options o;
    o.width = 64;
    o.height = 48;
    o.fps_num = 25;
    o.format = video::container::webm;
    o.crf = 40;
    {
        video::encoder enc(path, o);
        video::yuv_frame f;
        for (int k = 0; k < 20; ++k) {
            const auto b = frame_bytes(64, 48, k);
            video::bgra_to_yuv420(b.data(), 64 * 4, 64, 48, f);
            enc.write(f);
        }
        enc.finish();
    }
    const auto d = read_back(path);
    CHECK(d.frames == 20);
    CHECK(d.codec == "vp9");
    std::filesystem::remove(path);
}

TEST_CASE("video: an aborted encode leaves nothing, and an earlier video stays") {
    const auto dir = std::filesystem::temp_directory_path() / "kyvadlo-abort";
    std::filesystem::create_directories(dir);
    const auto path = (dir / "out.mp4").string();
    std::ofstream(path) << "earlier good video";
    {
        video::encoder_options o;
        o.width = 32;
        o.height = 32;
        video::encoder enc(path, o);
        video::yuv_frame f;
        const auto b = frame_bytes(32, 32, 0);
        video::bgra_to_yuv420(b.data(), 32 * 4, 32, 32, f);
        enc.write(f);
        // destroyed without finish(): as when a render fails or is interrupted
    }
    std::string content(64, '\0');
    std::FILE* fp = std::fopen(path.c_str(), "rb");
    REQUIRE(fp != nullptr);
    content.resize(std::fread(content.data(), 1, content.size(), fp));
    std::fclose(fp);
    CHECK(content == "earlier good video");
    int files = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
    CHECK(files == 1);
    std::filesystem::remove_all(dir);
}

TEST_CASE("video: odd sizes are refused") {
    video::encoder_options o;
    o.width = 101;
    o.height = 64;
    CHECK_THROWS_AS(video::encoder("/tmp/kyvadlo-odd.mp4", o), usage_error);
}
