#include "render/tile_damage.hpp"

namespace kyvadlo::render {

tile_damage::tile_damage(int width, int height)
    : w_(width), h_(height), nx_((width + tile - 1) / tile), ny_((height + tile - 1) / tile), set_(std::size_t(nx_) * std::size_t(ny_), 0) {}

std::vector<pixel_box> tile_damage::runs() const {
    std::vector<pixel_box> out;
    for (int j = 0; j < ny_; ++j) {
        const std::uint8_t* row = set_.data() + std::size_t(j) * std::size_t(nx_);
        for (int i = 0; i < nx_;) {
            if (!row[i]) {
                ++i;
                continue;
            }
            const int i0 = i;
            while (i < nx_ && row[i]) ++i;
            out.push_back({i0 * tile, j * tile, std::min(w_, i * tile), std::min(h_, (j + 1) * tile)});
        }
    }
    return out;
}

}  // namespace kyvadlo::render
