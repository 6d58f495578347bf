#include "render/contour.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <utility>

namespace kyvadlo::render {

namespace {

// An edge of the grid: horizontal (i,j)-(i+1,j) or vertical (i,j)-(i,j+1).
std::int64_t edge_key(int i, int j, bool vertical, int nx) {
    return (std::int64_t(j) * nx + i) * 2 + (vertical ? 1 : 0);
}

// Whether bytes p[0..8] are all equal.
bool same8(const std::uint8_t* p) {
    std::uint64_t x, y;
    std::memcpy(&x, p, 8);
    std::memcpy(&y, p + 1, 8);
    return x == y;
}

}  // namespace

std::vector<polyline> contour_lines(const grid2d& g, double level) {
    const int nx = g.nx, ny = g.ny;
    auto val = [&](int i, int j) { return g.values[std::size_t(j) * std::size_t(nx) + std::size_t(i)] - level; };
    auto xs = [&](int i) { return g.x0 + (g.x1 - g.x0) * i / (nx - 1); };
    auto ys = [&](int j) { return g.y0 + (g.y1 - g.y0) * j / (ny - 1); };

    // Crossing point on an edge, by linear interpolation.
    auto cross = [&](std::int64_t key) {
        const bool vertical = key & 1;
        const int i = int((key >> 1) % nx), j = int((key >> 1) / nx);
        const double a = val(i, j), b = vertical ? val(i, j + 1) : val(i + 1, j);
        const double t = a == b ? 0.5 : a / (a - b);
        return vertical ? point{xs(i), ys(j) + t * (ys(j + 1) - ys(j))}
                        : point{xs(i) + t * (xs(i + 1) - xs(i)), ys(j)};
    };

    // Segments between edge keys, cell by cell. Most cells hold none: their code is read off
    // the corners' signs before anything else.
    std::vector<std::uint8_t> above(g.values.size());
    for (std::size_t q = 0; q < above.size(); ++q) above[q] = g.values[q] - level > 0;
    std::vector<std::pair<std::int64_t, std::int64_t>> segs;
    for (int j = 0; j + 1 < ny; ++j) {
        const double* lo = g.values.data() + std::size_t(j) * std::size_t(nx);
        const double* hi = lo + nx;
        const std::uint8_t* a_lo = above.data() + std::size_t(j) * std::size_t(nx);
        const std::uint8_t* a_hi = a_lo + nx;
        for (int i = 0; i + 1 < nx; ++i) {
            // Eight cells at once where all their corners lie on one side (most of the grid):
            // nine bytes of each row equal one another exactly when each row's eight-byte
            // windows at i and i + 1 agree.
            while (i + 9 <= nx && same8(a_lo + i) && same8(a_hi + i) && a_lo[i] == a_hi[i]) i += 8;
            if (i + 1 >= nx) break;
            const int code = a_lo[i] | (a_lo[i + 1] << 1) | (a_hi[i + 1] << 2) | (a_hi[i] << 3);
            if (code == 0 || code == 15) continue;
            const double v00 = lo[i] - level, v10 = lo[i + 1] - level, v11 = hi[i + 1] - level, v01 = hi[i] - level;
            if (!(std::isfinite(v00) && std::isfinite(v10) && std::isfinite(v11) && std::isfinite(v01))) continue;
            const std::int64_t bottom = edge_key(i, j, false, nx), top = edge_key(i, j + 1, false, nx);
            const std::int64_t left = edge_key(i, j, true, nx), right = edge_key(i + 1, j, true, nx);
            auto add = [&](std::int64_t a, std::int64_t b) { segs.emplace_back(a, b); };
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

    // The crossed edges, sorted, each with its point and the (at most two: one from each cell
    // beside it) segments that end on it.
    std::vector<std::int64_t> edges;
    edges.reserve(2 * segs.size());
    for (const auto& [a, b] : segs) {
        edges.push_back(a);
        edges.push_back(b);
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    auto index = [&](std::int64_t key) { return std::size_t(std::lower_bound(edges.begin(), edges.end(), key) - edges.begin()); };
    constexpr std::size_t none = std::size_t(-1);
    std::vector<std::array<std::size_t, 2>> ends(edges.size(), {none, none});
    std::vector<std::pair<std::size_t, std::size_t>> seg_edges(segs.size());
    for (std::size_t s = 0; s < segs.size(); ++s) {
        seg_edges[s] = {index(segs[s].first), index(segs[s].second)};
        for (std::size_t e : {seg_edges[s].first, seg_edges[s].second}) ends[e][ends[e][0] == none ? 0 : 1] = s;
    }

    // Join segments into chains through their shared edges.
    std::vector<bool> used(segs.size(), false);
    auto next_from = [&](std::size_t e, std::size_t& seg) {
        for (std::size_t s : ends[e])
            if (s != none && !used[s]) {
                seg = s;
                return true;
            }
        return false;
    };
    std::vector<polyline> out;
    std::vector<std::size_t> chain;
    for (std::size_t s0 = 0; s0 < segs.size(); ++s0) {
        if (used[s0]) continue;
        used[s0] = true;
        chain.assign({seg_edges[s0].first, seg_edges[s0].second});
        for (int dir = 0; dir < 2; ++dir) {
            std::size_t s;
            while (next_from(chain.back(), s)) {
                used[s] = true;
                chain.push_back(seg_edges[s].first == chain.back() ? seg_edges[s].second : seg_edges[s].first);
            }
            std::reverse(chain.begin(), chain.end());
        }
        polyline pl;
        pl.reserve(chain.size());
        for (std::size_t e : chain) pl.push_back(cross(edges[e]));
        out.push_back(std::move(pl));
    }
    return out;
}

std::vector<std::vector<polyline>> trace_levels(const grid2d& g, const std::vector<double>& levels) {
    std::vector<std::vector<polyline>> out;
    out.reserve(levels.size());
    for (double lv : levels) out.push_back(contour_lines(g, lv));
    return out;
}

}  // namespace kyvadlo::render
