#include "render/contour.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace kyvadlo::render;

TEST_CASE("contour: a circle is one closed curve on the right radius") {
    grid2d g{-2, 2, -2, 2, 201, 201, {}};
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const double x = -2 + 4.0 * i / 200, y = -2 + 4.0 * j / 200;
            g.values.push_back(x * x + y * y);
        }
    const auto lines = contour_lines(g, 1.0);
    REQUIRE(lines.size() == 1);
    const auto& c = lines[0];
    CHECK(c.size() > 100);
    CHECK(std::hypot(c.front().x - c.back().x, c.front().y - c.back().y) < 1e-12);  // closed
    for (const auto& p : c) REQUIRE(std::fabs(std::hypot(p.x, p.y) - 1.0) < 2e-4);  // within the grid's linear error
}

TEST_CASE("contour: two separate level sets and an open curve") {
    grid2d g{-4, 4, -1, 1, 161, 41, {}};
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const double x = -4 + 8.0 * i / 160, y = -1 + 2.0 * j / 40;
            g.values.push_back(std::cos(x * 3.14159265358979 / 2) + 0.1 * y);
        }
    // cos(pi x / 2) = 0.5 crosses the strip in separate open curves.
    const auto lines = contour_lines(g, 0.5);
    CHECK(lines.size() == 4);
    for (const auto& l : lines) CHECK(std::hypot(l.front().x - l.back().x, l.front().y - l.back().y) > 1.0);
}
