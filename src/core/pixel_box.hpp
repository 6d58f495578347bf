// A box of whole pixels, shared by the stages that draw frames and convert them.
#pragma once

namespace kyvadlo {

// Pixels [x0, x1) x [y0, y1) of an image.
struct pixel_box {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};

}  // namespace kyvadlo
