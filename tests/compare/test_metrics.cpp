// The comparison's numbers on images whose answers are known.
#include "compare/metrics.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace kyvadlo::compare;

namespace {
image flat(int w, int h, std::uint8_t v) {
    image im;
    im.width = w;
    im.height = h;
    im.rgb.assign(std::size_t(w) * h * 3, v);
    return im;
}
}  // namespace

TEST_CASE("compare: identical images") {
    const auto a = flat(20, 10, 128);
    const auto r = compare_images(a, a, {});
    CHECK(r.within);
    CHECK(r.max_channel_diff == 0);
    CHECK(r.pixels_over == 0);
    CHECK(r.rms == 0.0);
    CHECK(r.ssim == doctest::Approx(1.0));
}

TEST_CASE("compare: RMS is matplotlib's sqrt(mean((a-b)^2)) over RGB on 0-255") {
    auto a = flat(10, 10, 100), b = flat(10, 10, 100);
    // One pixel's red channel off by 30: mean of squares = 900 / 300.
    b.rgb[0] = 130;
    const auto r = compare_images(a, b, {1, 0, -1});
    CHECK(r.rms == doctest::Approx(std::sqrt(900.0 / 300.0)));
    CHECK(r.max_channel_diff == 30);
    CHECK(r.pixels_over == 1);
    CHECK_FALSE(r.within);
    CHECK(compare_images(a, b, {1, 1, -1}).within);         // one pixel allowed
    CHECK(compare_images(a, b, {30, 0, -1}).within);        // threshold at the difference
    CHECK_FALSE(compare_images(a, b, {30, 0, 1.0}).within);  // but the RMS bound is exceeded
}

TEST_CASE("compare: a size mismatch is a difference") {
    const auto r = compare_images(flat(10, 10, 0), flat(11, 10, 0), {255, 1000000, -1});
    CHECK_FALSE(r.same_size);
    CHECK_FALSE(r.within);
    CHECK(r.summary() == "different sizes");
}

TEST_CASE("compare: SSIM drops with structure, not with a uniform offset alone") {
    image a = flat(32, 32, 0), b;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            for (int c = 0; c < 3; ++c) a.rgb[(std::size_t(y) * 32 + x) * 3 + c] = std::uint8_t((x / 4 + y / 4) % 2 ? 220 : 30);
    b = a;
    for (auto& v : b.rgb) v = std::uint8_t(255 - v);  // inverted structure
    CHECK(compare_images(a, b, {}).ssim < 0.0);
    CHECK(compare_images(a, a, {}).ssim == doctest::Approx(1.0));
}

TEST_CASE("compare: the side-by-side image is expected | difference | actual") {
    auto a = flat(10, 6, 255), b = flat(10, 6, 255);
    b.rgb[(std::size_t(2) * 10 + 3) * 3] = 0;  // pixel (3, 2) of the actual differs
    const auto s = side_by_side(a, b, 1);
    CHECK(s.width == 3 * 10 + 2 * 4);
    CHECK(s.height == 6);
    CHECK(s.at(10 + 4 + 3, 2, 0) == 230);  // red in the difference panel
    CHECK(s.at(10 + 4 + 3, 2, 1) == 0);
    CHECK(s.at(2 * (10 + 4) + 3, 2, 0) == 0);  // the actual's pixel
    // Enlarged twice: each pixel a 2 x 2 block, the same picture.
    const auto s2 = side_by_side(a, b, 1, 2);
    CHECK(s2.width == 2 * s.width);
    CHECK(s2.height == 2 * s.height);
    for (int y = 0; y < s2.height; ++y)
        for (int x = 0; x < s2.width; ++x)
            for (int c = 0; c < 3; ++c) REQUIRE(s2.at(x, y, c) == s.at(x / 2, y / 2, c));
}
