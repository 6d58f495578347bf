// The map of 32-pixel tiles that animations restore and convert: what is marked comes back as
// runs of tiles, clipped to the surface, and nothing else does.
#include "render/tile_damage.hpp"

#include <doctest/doctest.h>

#include <vector>

using namespace kyvadlo;

namespace {

bool same(const std::vector<pixel_box>& a, const std::vector<pixel_box>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].x0 != b[i].x0 || a[i].y0 != b[i].y0 || a[i].x1 != b[i].x1 || a[i].y1 != b[i].y1) return false;
    return true;
}

}  // namespace

TEST_CASE("tile damage: boxes marked come back as runs of whole tiles, clipped to the surface") {
    render::tile_damage none(100, 70);
    none.mark({10, 10, 10, 20});  // empty
    CHECK(none.runs().empty());

    // A box across the corner of four tiles, marked either way.
    const std::vector<pixel_box> corner = {{0, 0, 64, 32}, {0, 32, 64, 64}};
    render::tile_damage big(100, 70), small(100, 70);
    big.mark({30, 31, 34, 33});
    small.mark_small({30, 31, 34, 33});
    CHECK(same(big.runs(), corner));
    CHECK(same(small.runs(), corner));
    // Inside one tile; at the surface's last, partial tiles (100 = 3 * 32 + 4, 70 = 2 * 32 + 6).
    render::tile_damage one(100, 70);
    one.mark_small({97, 65, 99, 68});
    CHECK(same(one.runs(), {{96, 64, 100, 70}}));

    // Neighbours in a row join, a gap splits them, rows stay apart; what reaches past the
    // surface is clipped.
    render::tile_damage rows(100, 70);
    rows.mark({-5, 40, 40, 41});
    rows.mark({97, 40, 500, 41});
    rows.mark({33, 0, 34, 1});
    CHECK(same(rows.runs(), {{32, 0, 64, 32}, {0, 32, 64, 64}, {96, 32, 100, 64}}));
    rows.mark({64, 50, 65, 51});
    CHECK(same(rows.runs(), {{32, 0, 64, 32}, {0, 32, 100, 64}}));
}
