#include "render/color.hpp"

#include <algorithm>
#include <cmath>

namespace kyvadlo::render {

namespace {
int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// Control points of the maps (matplotlib's viridis and cividis, 9 evenly spaced samples),
// interpolated linearly in sRGB.
constexpr std::array<std::array<double, 3>, 9> viridis_pts{{{0.267, 0.005, 0.329},
                                                             {0.279, 0.175, 0.483},
                                                             {0.230, 0.322, 0.546},
                                                             {0.173, 0.449, 0.558},
                                                             {0.128, 0.567, 0.551},
                                                             {0.135, 0.683, 0.507},
                                                             {0.267, 0.749, 0.441},
                                                             {0.478, 0.821, 0.318},
                                                             {0.993, 0.906, 0.144}}};
constexpr std::array<std::array<double, 3>, 9> cividis_pts{{{0.000, 0.135, 0.305},
                                                             {0.119, 0.212, 0.427},
                                                             {0.290, 0.293, 0.420},
                                                             {0.403, 0.376, 0.435},
                                                             {0.502, 0.463, 0.459},
                                                             {0.612, 0.549, 0.451},
                                                             {0.733, 0.639, 0.412},
                                                             {0.863, 0.737, 0.337},
                                                             {0.995, 0.906, 0.217}}};
}  // namespace

bool parse_color(std::string_view t, color& out) {
    if (!(t.size() == 7 || t.size() == 9) || t[0] != '#') return false;
    double ch[4] = {0, 0, 0, 1};
    for (std::size_t i = 0; i * 2 + 1 < t.size(); ++i) {
        const int hi = hex_digit(t[1 + 2 * i]), lo = hex_digit(t[2 + 2 * i]);
        if (hi < 0 || lo < 0) return false;
        ch[i] = (hi * 16 + lo) / 255.0;
    }
    out = {ch[0], ch[1], ch[2], ch[3]};
    return true;
}

color sample(colormap map, double t) {
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    if (map == colormap::grey) return {t, t, t, 1.0};
    const auto& pts = map == colormap::viridis ? viridis_pts : cividis_pts;
    const double x = t * double(pts.size() - 1);
    const std::size_t i = std::min(pts.size() - 2, std::size_t(x));
    const double f = x - double(i);
    color c;
    c.r = pts[i][0] + f * (pts[i + 1][0] - pts[i][0]);
    c.g = pts[i][1] + f * (pts[i + 1][1] - pts[i][1]);
    c.b = pts[i][2] + f * (pts[i + 1][2] - pts[i][2]);
    return c;
}

bool parse_colormap(std::string_view name, colormap& out) {
    if (name == "viridis") out = colormap::viridis;
    else if (name == "cividis") out = colormap::cividis;
    else if (name == "grey") out = colormap::grey;
    else return false;
    return true;
}

double relative_luminance(color c) {
    const auto linear = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
    return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
}

double contrast_ratio(color a, color b) {
    const double la = relative_luminance(a), lb = relative_luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

color with_contrast(color c, color bg, double alpha, double ratio) {
    const auto mixed = [](color a, color b, double t) {
        return color{a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b), a.a};
    };
    const auto shown = [&](color x) { return mixed(bg, x, alpha); };
    if (contrast_ratio(shown(c), bg) >= ratio) return c;
    const color away = relative_luminance(bg) > 0.18 ? color{0, 0, 0, c.a} : color{1, 1, 1, c.a};
    double lo = 0, hi = 1;  // the least mix towards `away` that reaches the ratio, to 1/1024
    for (int i = 0; i < 10; ++i) {
        const double t = 0.5 * (lo + hi);
        (contrast_ratio(shown(mixed(c, away, t)), bg) >= ratio ? hi : lo) = t;
    }
    return mixed(c, away, hi);
}

}  // namespace kyvadlo::render
