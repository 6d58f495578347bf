// BGRA -> yuv420p: against the BT.709 limited-range formula in double precision, and the
// vector path byte for byte against the portable one (so frames do not depend on the CPU).
#include "video/yuv.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace kyvadlo;

namespace {

std::vector<std::uint8_t> random_bgra(int h, int stride, unsigned seed) {
    std::vector<std::uint8_t> b(std::size_t(stride) * h);
    std::mt19937 rng(seed);
    for (auto& c : b) c = std::uint8_t(rng());
    return b;
}

}  // namespace

TEST_CASE("yuv: every sample within 0.51 levels of the BT.709 formula") {
    const int w = 70, h = 6, stride = 4 * w + 8;
    const auto b = random_bgra(h, stride, 7);
    video::yuv_frame f;
    video::bgra_to_yuv420(b.data(), stride, w, h, f);
    const double kr = 0.2126, kb = 0.0722, kg = 1 - kr - kb;
    auto px = [&](int i, int j, int c) { return double(b[std::size_t(j) * stride + 4 * std::size_t(i) + std::size_t(c)]); };
    double worst = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const double y = 16 + 219.0 / 255 * (kr * px(i, j, 2) + kg * px(i, j, 1) + kb * px(i, j, 0));
            worst = std::max(worst, std::fabs(y - f.y[std::size_t(j) * w + i]));
        }
    for (int j = 0; j < h / 2; ++j)
        for (int i = 0; i < w / 2; ++i) {
            double r = 0, g = 0, bl = 0;
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx) {
                    r += 0.25 * px(2 * i + dx, 2 * j + dy, 2);
                    g += 0.25 * px(2 * i + dx, 2 * j + dy, 1);
                    bl += 0.25 * px(2 * i + dx, 2 * j + dy, 0);
                }
            const double yl = kr * r + kg * g + kb * bl;
            const double cb = 128 + 224.0 / 255 * (bl - yl) / 1.8556, cr = 128 + 224.0 / 255 * (r - yl) / 1.5748;
            worst = std::max(worst, std::fabs(cb - f.u[std::size_t(j) * (w / 2) + i]));
            worst = std::max(worst, std::fabs(cr - f.v[std::size_t(j) * (w / 2) + i]));
        }
    CHECK(worst < 0.51);
}

TEST_CASE("yuv: white, black and greys land exactly on the limited-range levels") {
    for (int grey : {0, 1, 127, 128, 254, 255}) {
        std::vector<std::uint8_t> b(4 * 64 * 2, std::uint8_t(grey));
        video::yuv_frame f;
        video::bgra_to_yuv420(b.data(), 4 * 64, 64, 2, f);
        CHECK(int(f.y[0]) == int(std::lround(16 + 219.0 * grey / 255)));
        CHECK(int(f.y[127]) == int(f.y[0]));
        CHECK(int(f.u[31]) == 128);
        CHECK(int(f.v[0]) == 128);
    }
}

TEST_CASE("yuv: the vector path gives the portable path's bytes") {
    for (int w : {2, 30, 32, 34, 96, 1922}) {
        const int h = 8, stride = 4 * w + 4 * (w % 3);
        const auto b = random_bgra(h, stride, unsigned(w));
        video::yuv_frame fast, slow;
        video::bgra_to_yuv420(b.data(), stride, w, h, fast);
        video::bgra_to_yuv420_portable(b.data(), stride, w, h, slow);
        CHECK(fast.y == slow.y);
        CHECK(fast.u == slow.u);
        CHECK(fast.v == slow.v);
    }
}
