// Where a frame's drawing changed an image surface, as a map of 32 x 32-pixel tiles: boxes of
// any shape and number (a cloud's 20 000 squares, a trail's hull) are marked in it as they are
// drawn and read back as runs of tiles, row by row, which restoring a background and
// converting colours take at once.
#pragma once

#include "core/pixel_box.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace kyvadlo::render {

class tile_damage {
public:
    static constexpr int tile = 32;  // even, for chroma's 2 x 2 blocks

    tile_damage(int width, int height);

    // The tiles that `b` (device pixels; clipped to the surface) touches.
    void mark(const pixel_box& b) {
        if (b.empty()) return;
        const int i0 = std::max(0, b.x0 / tile), i1 = std::min(nx_ - 1, (b.x1 - 1) / tile);
        const int j0 = std::max(0, b.y0 / tile), j1 = std::min(ny_ - 1, (b.y1 - 1) / tile);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i) set_[std::size_t(j) * std::size_t(nx_) + std::size_t(i)] = 1;
    }

    // The same for a box narrower and shorter than a tile (a cloud's square): its corners'
    // tiles, without a loop.
    void mark_small(const pixel_box& b) {
        const int i0 = std::max(0, b.x0 / tile), i1 = std::min(nx_ - 1, (b.x1 - 1) / tile);
        const int j0 = std::max(0, b.y0 / tile), j1 = std::min(ny_ - 1, (b.y1 - 1) / tile);
        std::uint8_t* r0 = set_.data() + std::size_t(j0) * std::size_t(nx_);
        std::uint8_t* r1 = set_.data() + std::size_t(j1) * std::size_t(nx_);
        r0[i0] = r0[i1] = r1[i0] = r1[i1] = 1;
    }

    // The marked tiles as boxes, one per run of neighbours in a row of tiles, clipped to the
    // surface; top to bottom, left to right.
    std::vector<pixel_box> runs() const;

private:
    int w_, h_, nx_, ny_;
    std::vector<std::uint8_t> set_;
};

}  // namespace kyvadlo::render
