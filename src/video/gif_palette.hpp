// A GIF's palette: the colours of every frame counted, then cut by median cut (Heckbert, "Color
// image quantization for frame buffer display", SIGGRAPH 1982) into at most 255 boxes, each
// giving one colour; and the nearest palette colour of any colour, remembered as it is asked.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace kyvadlo::video {

using rgb = std::array<std::uint8_t, 3>;

class colour_counts {
public:
    colour_counts();
    void add(const std::uint8_t* rgba, std::size_t pixels);
    // At most `size` colours. A box in which one colour holds at least half the pixels gives
    // that colour exactly (a flat background stays flat, with no dithering noise); another box
    // its pixels' mean. Deterministic: ties go to the lower colour.
    std::vector<rgb> median_cut(std::size_t size) const;

private:
    std::vector<std::uint32_t> count_;  // by 0xRRGGBB, saturating
};

class nearest_colour {
public:
    explicit nearest_colour(std::vector<rgb> palette);
    std::uint8_t operator()(int r, int g, int b);  // each 0-255
    const std::vector<rgb>& palette() const { return palette_; }

private:
    std::vector<rgb> palette_;
    std::vector<std::uint16_t> memo_;  // by 0xRRGGBB; 0xffff: not asked yet
};

}  // namespace kyvadlo::video
