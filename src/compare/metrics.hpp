// Comparing two images: the numbers a test suite needs to decide, and a picture to look at.
#pragma once

#include "compare/image.hpp"

#include <string>

namespace kyvadlo::compare {

struct tolerance {
    int threshold = 1;             // a pixel differs when some channel differs by more (0-255)
    long long max_pixels = 0;      // at most this many differing pixels
    double max_rms = -1;           // and at most this RMS (< 0: not checked)
};

struct result {
    bool same_size = true;
    int max_channel_diff = 0;      // largest |a - b| over pixels and RGB channels, 0-255
    long long pixels_over = 0;     // pixels whose largest channel difference > threshold
    double rms = 0;                // sqrt(mean((a - b)^2)) over RGB channels on 0-255 (matplotlib's compare_images)
    double ssim = 1;               // mean SSIM of the luminance, 7x7 windows (Wang et al. 2004)
    bool within = true;            // the verdict under the tolerance
    std::string summary() const;
};

result compare_images(const image& expected, const image& actual, const tolerance& tol);

// expected | difference | actual, side by side; the difference shows pixels over the threshold
// in red and smaller differences as grey, amplified.
// Each pixel drawn as scale x scale (nearest neighbour), so that a figure rasterised at a low
// resolution can be read (at 50 dpi its labels are 5 px high).
image side_by_side(const image& expected, const image& actual, int threshold, int scale = 1);

}  // namespace kyvadlo::compare
