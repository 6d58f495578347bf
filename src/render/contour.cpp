#include "render/contour.hpp"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace kyvadlo::render {

namespace {

// An edge of the grid: horizontal (i,j)-(i+1,j) or vertical (i,j)-(i,j+1).
std::int64_t edge_key(int i, int j, bool vertical, int nx) {
    return (std::int64_t(j) * nx + i) * 2 + (vertical ? 1 : 0);
}

}  // namespace

std::vector<polyline> contour_lines(const grid2d& g, double level) {
    const int nx = g.nx, ny = g.ny;
    auto val = [&](int i, int j) { return g.values[std::size_t(j) * nx + i] - level; };
    auto xs = [&](int i) { return g.x0 + (g.x1 - g.x0) * i / (nx - 1); };
    auto ys = [&](int j) { return g.y0 + (g.y1 - g.y0) * j / (ny - 1); };

    // Crossing point on an edge, by linear interpolation.
    auto cross = [&](int i, int j, bool vertical) {
        const double a = val(i, j), b = vertical ? val(i, j + 1) : val(i + 1, j);
        const double t = a == b ? 0.5 : a / (a - b);
        return vertical ? point{xs(i), ys(j) + t * (ys(j + 1) - ys(j))}
                        : point{xs(i) + t * (xs(i + 1) - xs(i)), ys(j)};
    };

    // Segments between edge keys.
    std::vector<std::pair<std::int64_t, std::int64_t>> segs;
    std::unordered_map<std::int64_t, point> where;
    auto add = [&](std::int64_t a, std::int64_t b) { segs.emplace_back(a, b); };
    for (int j = 0; j + 1 < ny; ++j) {
        for (int i = 0; i + 1 < nx; ++i) {
            const double v00 = val(i, j), v10 = val(i + 1, j), v11 = val(i + 1, j + 1), v01 = val(i, j + 1);
            if (!(std::isfinite(v00) && std::isfinite(v10) && std::isfinite(v11) && std::isfinite(v01))) continue;
            const int code = (v00 > 0) | ((v10 > 0) << 1) | ((v11 > 0) << 2) | ((v01 > 0) << 3);
            if (code == 0 || code == 15) continue;
            const std::int64_t bottom = edge_key(i, j, false, nx), top = edge_key(i, j + 1, false, nx);
            const std::int64_t left = edge_key(i, j, true, nx), right = edge_key(i + 1, j, true, nx);
            auto mark = [&](std::int64_t k, int ei, int ej, bool vert) {
                if (!where.count(k)) where[k] = cross(ei, ej, vert);
            };
            mark(bottom, i, j, false);
            mark(top, i, j + 1, false);
            mark(left, i, j, true);
            mark(right, i + 1, j, true);
            const bool centre_up = (v00 + v10 + v11 + v01) > 0;
            switch (code) {
            case 1: case 14: add(left, bottom); break;
            case 2: case 13: add(bottom, right); break;
            case 3: case 12: add(left, right); break;
            case 4: case 11: add(right, top); break;
            case 6: case 9: add(bottom, top); break;
            case 7: case 8: add(left, top); break;
            case 5:
                if (centre_up) { add(left, top); add(bottom, right); }
                else { add(left, bottom); add(right, top); }
                break;
            case 10:
                if (centre_up) { add(left, bottom); add(right, top); }
                else { add(left, top); add(bottom, right); }
                break;
            default: break;
            }
        }
    }

    // Join segments into chains through their shared edges.
    std::unordered_multimap<std::int64_t, std::size_t> at;
    for (std::size_t s = 0; s < segs.size(); ++s) {
        at.emplace(segs[s].first, s);
        at.emplace(segs[s].second, s);
    }
    std::vector<bool> used(segs.size(), false);
    auto next_from = [&](std::int64_t key, std::size_t& seg) {
        auto range = at.equal_range(key);
        for (auto it = range.first; it != range.second; ++it)
            if (!used[it->second]) {
                seg = it->second;
                return true;
            }
        return false;
    };
    std::vector<polyline> out;
    for (std::size_t s0 = 0; s0 < segs.size(); ++s0) {
        if (used[s0]) continue;
        used[s0] = true;
        std::vector<std::int64_t> chain{segs[s0].first, segs[s0].second};
        for (int dir = 0; dir < 2; ++dir) {
            std::size_t s;
            while (next_from(chain.back(), s)) {
                used[s] = true;
                chain.push_back(segs[s].first == chain.back() ? segs[s].second : segs[s].first);
            }
            std::reverse(chain.begin(), chain.end());
        }
        polyline pl;
        pl.reserve(chain.size());
        for (auto k : chain) pl.push_back(where[k]);
        out.push_back(std::move(pl));
    }
    return out;
}

}  // namespace kyvadlo::render
