// Colour conversion for the video stage: Cairo's BGRA frames to yuv420p, BT.709 limited range.
#pragma once

#include "core/huge_pages.hpp"
#include "core/pixel_box.hpp"

#include <cstdint>
#include <vector>

namespace kyvadlo::video {

// One frame in yuv420p, BT.709 limited range.
struct yuv_frame {
    int width = 0, height = 0;
    // The luma plane of a 1080p frame in huge pages (core/huge_pages.hpp); the chroma planes,
    // a quarter of it each, would waste most of one.
    std::vector<std::uint8_t, huge_page_allocator<std::uint8_t>> y;
    std::vector<std::uint8_t> u, v;
};

// BGRA (Cairo's ARGB32 on little-endian, opaque) to yuv420p with the BT.709 matrix, limited
// range; chroma is the mean of each 2x2 block. Integer arithmetic with 15-bit coefficients:
// the AVX2 path (taken where the CPU has it) and the portable path give the same bytes.
void bgra_to_yuv420(const std::uint8_t* bgra, int stride, int width, int height, yuv_frame& out);

// Only the pixels in `boxes` (each grown to even corners and clipped to the frame) of a frame
// that `out` already holds at this size: the same bytes there as converting the whole frame.
void bgra_to_yuv420_boxes(const std::uint8_t* bgra, int stride, int width, int height, const std::vector<pixel_box>& boxes,
                          yuv_frame& out);

// The same with the vector path switched off (for the test that both agree).
void bgra_to_yuv420_portable(const std::uint8_t* bgra, int stride, int width, int height, yuv_frame& out);

}  // namespace kyvadlo::video
