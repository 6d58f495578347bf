#include "compare/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace kyvadlo::compare {

std::string result::summary() const {
    if (!same_size) return "different sizes";
    return fmt::format("max channel difference {}, {} pixel(s) over the threshold, RMS {:.4f}, SSIM {:.6f}",
                       max_channel_diff, pixels_over, rms, ssim);
}

namespace {

double ssim_luminance(const image& a, const image& b) {
    const int w = a.width, h = a.height, r = 3;  // 7x7 windows
    if (w < 2 * r + 1 || h < 2 * r + 1) return 1.0;
    auto lum = [](const image& im, int x, int y) {
        return 0.299 * im.at(x, y, 0) + 0.587 * im.at(x, y, 1) + 0.114 * im.at(x, y, 2);
    };
    // Integral images of x, y, x^2, y^2, xy.
    const std::size_t W = std::size_t(w) + 1;
    std::vector<double> sx(W * (h + 1)), sy(sx.size()), sxx(sx.size()), syy(sx.size()), sxy(sx.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double p = lum(a, x, y), q = lum(b, x, y);
            const std::size_t i = (y + 1) * W + (x + 1), up = y * W + (x + 1), left = (y + 1) * W + x, diag = y * W + x;
            sx[i] = p + sx[up] + sx[left] - sx[diag];
            sy[i] = q + sy[up] + sy[left] - sy[diag];
            sxx[i] = p * p + sxx[up] + sxx[left] - sxx[diag];
            syy[i] = q * q + syy[up] + syy[left] - syy[diag];
            sxy[i] = p * q + sxy[up] + sxy[left] - sxy[diag];
        }
    auto box = [&](const std::vector<double>& s, int x0, int y0, int x1, int y1) {
        return s[y1 * W + x1] - s[y0 * W + x1] - s[y1 * W + x0] + s[y0 * W + x0];
    };
    const double c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2), n = 49.0;
    double total = 0;
    long long count = 0;
    for (int y = 0; y + 2 * r + 1 <= h; ++y)
        for (int x = 0; x + 2 * r + 1 <= w; ++x) {
            const int x1 = x + 2 * r + 1, y1 = y + 2 * r + 1;
            const double mx = box(sx, x, y, x1, y1) / n, my = box(sy, x, y, x1, y1) / n;
            const double vx = box(sxx, x, y, x1, y1) / n - mx * mx, vy = box(syy, x, y, x1, y1) / n - my * my;
            const double cxy = box(sxy, x, y, x1, y1) / n - mx * my;
            total += ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
            ++count;
        }
    return total / double(count);
}

}  // namespace

result compare_images(const image& e, const image& a, const tolerance& tol) {
    result r;
    if (e.width != a.width || e.height != a.height) {
        r.same_size = false;
        r.within = false;
        return r;
    }
    double sq = 0;
    for (int y = 0; y < e.height; ++y)
        for (int x = 0; x < e.width; ++x) {
            int worst = 0;
            for (int c = 0; c < 3; ++c) {
                const int d = std::abs(int(e.at(x, y, c)) - int(a.at(x, y, c)));
                worst = std::max(worst, d);
                sq += double(d) * d;
            }
            r.max_channel_diff = std::max(r.max_channel_diff, worst);
            if (worst > tol.threshold) ++r.pixels_over;
        }
    r.rms = std::sqrt(sq / (3.0 * e.width * e.height));
    r.ssim = ssim_luminance(e, a);
    r.within = r.pixels_over <= tol.max_pixels && (tol.max_rms < 0 || r.rms <= tol.max_rms);
    return r;
}

namespace {
image enlarged(const image& in, int k) {
    if (k <= 1) return in;
    image out;
    out.width = in.width * k;
    out.height = in.height * k;
    out.rgb.resize(std::size_t(out.width) * std::size_t(out.height) * 3);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 3; ++c) out.rgb[(std::size_t(y) * std::size_t(out.width) + std::size_t(x)) * 3 + std::size_t(c)] = in.at(x / k, y / k, c);
    return out;
}
}  // namespace

image side_by_side(const image& e, const image& a, int threshold, int scale) {
    const int w = std::max(e.width, a.width), h = std::max(e.height, a.height), gap = 4;
    image out;
    out.width = 3 * w + 2 * gap;
    out.height = h;
    out.rgb.assign(std::size_t(out.width) * h * 3, 200);  // grey background and gaps
    auto put = [&](int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        const std::size_t i = (std::size_t(y) * out.width + x) * 3;
        out.rgb[i] = r;
        out.rgb[i + 1] = g;
        out.rgb[i + 2] = b;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool in_e = x < e.width && y < e.height, in_a = x < a.width && y < a.height;
            if (in_e) put(x, y, e.at(x, y, 0), e.at(x, y, 1), e.at(x, y, 2));
            if (in_a) put(2 * (w + gap) + x, y, a.at(x, y, 0), a.at(x, y, 1), a.at(x, y, 2));
            int worst = 255;  // outside one image: all different
            if (in_e && in_a) {
                worst = 0;
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int(e.at(x, y, c)) - int(a.at(x, y, c))));
            }
            if (worst > threshold) put(w + gap + x, y, 230, 0, 0);
            else {
                const auto v = static_cast<std::uint8_t>(255 - std::min(255, 40 * worst));
                put(w + gap + x, y, v, v, v);
            }
        }
    return enlarged(out, scale);
}

}  // namespace kyvadlo::compare
