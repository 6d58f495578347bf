// What a legend or a page text covers, and the place of legend = "best".
#include "render/coverage.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace kyvadlo::render;

TEST_CASE("coverage: samples one a pt along a polyline, however densely it is given") {
    const rect page{0, 0, 100, 100};
    std::vector<point> sparse{{0, 10}, {10, 10}}, dense;
    for (int i = 0; i <= 40; ++i) dense.push_back({0.25 * i, 10});
    std::vector<point> a, b;
    add_samples(sparse, page, a);
    add_samples(dense, page, b);
    // 0, 1, ..., 10 pt along: 11 samples either way.
    CHECK(a.size() == 11);
    CHECK(b.size() == 11);
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].x == doctest::Approx(double(i)).epsilon(1e-12));
        CHECK(b[i].x == doctest::Approx(double(i)).epsilon(1e-12));
    }
    // A gap (NaN) breaks the line: no samples across it; points outside the clip are dropped.
    std::vector<point> gapped{{0, 0}, {2, 0}, {std::numeric_limits<double>::quiet_NaN(), 0}, {50, 0}, {52, 0}};
    std::vector<point> c;
    add_samples(gapped, {0, -1, 51, 2}, c);
    CHECK(c.size() == 5);  // 0, 1, 2 and 50, 51; 52 lies outside
}

TEST_CASE("coverage: samples inside a box and texts overlapping it") {
    page_marks m;
    m.samples = {{1, 1}, {5, 5}, {9, 9}, {20, 20}};
    m.texts = {{8, 8, 4, 4}, {10, 0, 5, 5}, {30, 30, 2, 2}};
    const coverage c = covered({0, 0, 10, 10}, m);
    CHECK(c.samples == 3);
    CHECK(c.texts == 1);  // {10, 0, ...} only touches the box's edge
    CHECK(c.any());
    CHECK_FALSE(covered({40, 40, 5, 5}, m).any());
    CHECK(overlaps({0, 0, 2, 2}, {1, 1, 2, 2}));
    CHECK_FALSE(overlaps({0, 0, 2, 2}, {2, 0, 2, 2}));
}

TEST_CASE("coverage: the least covered place, fewest texts first, then samples, then the first") {
    const std::vector<rect> places{{0, 0, 10, 10}, {50, 0, 10, 10}, {0, 50, 10, 10}, {50, 50, 10, 10}};
    page_marks m;
    // The top left holds a curve, the top right a text, the bottom left two samples.
    for (int i = 0; i < 10; ++i) m.samples.push_back({double(i), 5});
    m.texts.push_back({52, 2, 4, 4});
    m.samples.push_back({5, 55});
    m.samples.push_back({6, 55});
    m.samples.push_back({55, 55});
    // Bottom right: one sample, no text.
    CHECK(least_covered(places, m) == 3);
    // One more sample there: the bottom left and right tie at two; the first of them wins.
    m.samples.push_back({56, 56});
    CHECK(least_covered(places, m) == 2);
    // A text costs more than any stretch of curve: ten samples beat one text.
    m.texts.push_back({5, 52, 2, 2});
    m.texts.push_back({52, 52, 2, 2});
    CHECK(least_covered(places, m) == 0);
    // Nothing anywhere: the first place (the top right of legend = "best"'s list).
    CHECK(least_covered(places, page_marks{}) == 0);
}
