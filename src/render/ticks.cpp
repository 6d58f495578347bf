#include "render/ticks.hpp"

#include <cmath>
#include <numbers>
#include <numeric>

#include <fmt/format.h>

namespace kyvadlo::render {

namespace {

constexpr double pi = std::numbers::pi;
constexpr const char* minus = "\u2212";

double nice_step(double range, int target) {
    const double raw = range / std::max(1, target);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw * 0.999) return m * mag;
    return 10 * mag;
}

std::vector<tick> linear_ticks(double lo, double hi, int target, char decimal) {
    std::vector<tick> t;
    const double step = nice_step(hi - lo, target);
    const double e = std::floor(std::log10(step) + 1e-9);
    const bool two_and_half = std::fabs(step / std::pow(10.0, e) - 2.5) < 1e-9;
    const int decimals = std::max(0, int(-e) + (two_and_half ? 1 : 0));
    const long first = long(std::ceil(lo / step - 1e-9)), last = long(std::floor(hi / step + 1e-9));
    for (long k = first; k <= last; ++k) {
        const double v = double(k) * step;
        t.push_back({v, format_tick_number(v, decimals, decimal), true});
    }
    return t;
}

std::vector<tick> pi_ticks(double lo, double hi, int target) {
    // Steps pi/4, pi/2, pi, 2 pi, ...: the smallest with at most target + 2 ticks.
    long denom = 4, mult = 1;  // step = mult * pi / denom
    auto count = [&] { return (hi - lo) / (double(mult) * pi / double(denom)); };
    while (count() > target + 1) {
        if (denom > 1) denom /= 2;
        else mult *= 2;
    }
    const double step = double(mult) * pi / double(denom);
    std::vector<tick> t;
    const long first = long(std::ceil(lo / step - 1e-9)), last = long(std::floor(hi / step + 1e-9));
    for (long k = first; k <= last; ++k) t.push_back({double(k) * step, pi_label(k * mult, denom), true});
    return t;
}

std::vector<tick> degree_ticks(double lo, double hi, int target) {
    const double d = 180.0 / pi;
    std::vector<tick> t;
    double step = 90;
    for (double s : {1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 45.0, 60.0, 90.0})
        if ((hi - lo) * d / s <= target + 1) {
            step = s;
            break;
        }
    const long first = long(std::ceil(lo * d / step - 1e-9)), last = long(std::floor(hi * d / step + 1e-9));
    for (long k = first; k <= last; ++k)
        t.push_back({double(k) * step / d, fmt::format("{}°", format_tick_number(double(k) * step, 0)), true});
    return t;
}

std::vector<tick> log_ticks(double lo, double hi, int target) {
    std::vector<tick> t;
    const int e0 = int(std::floor(std::log10(lo) + 1e-9)), e1 = int(std::ceil(std::log10(hi) - 1e-9));
    // About `target` labelled decades (at most 8), so that a narrow panel's labels do not meet.
    const int per = std::clamp(target, 1, 8);
    const int every = std::max(1, (e1 - e0 + per - 1) / per);
    for (int e = e0; e <= e1; ++e) {
        const double base = std::pow(10.0, e);
        if (base >= lo * (1 - 1e-9) && base <= hi * (1 + 1e-9)) {
            std::string label;
            if ((e - e0) % every == 0)
                label = e == 0 ? "1" : e == 1 ? "10" : fmt::format("10<sup>{}{}</sup>", e < 0 ? minus : "", std::abs(e));
            t.push_back({base, label, true});
        }
        if (every == 1)
            for (int m = 2; m <= 9; ++m) {
                const double v = m * base;
                if (v >= lo && v <= hi) t.push_back({v, "", false});
            }
    }
    return t;
}

}  // namespace

std::string format_tick_number(double v, int decimals, char decimal) {
    if (std::fabs(v) < 0.5 * std::pow(10.0, -decimals)) return "0";
    std::string s = fmt::format("{}{:.{}f}", v < 0 ? minus : "", std::fabs(v), decimals);
    if (decimal != '.')
        for (char& c : s)
            if (c == '.') c = decimal;
    return s;
}

std::string figure_number(std::string_view f, char decimal) {
    const auto digit = [&](std::size_t i) { return i < f.size() && f[i] >= '0' && f[i] <= '9'; };
    std::string out;
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (f[i] == '.' && i > 0 && digit(i - 1) && digit(i + 1)) out += decimal;
        else if (f[i] == '-' && (digit(i + 1) || (i + 1 < f.size() && f[i + 1] == '.'))) out += minus;
        else out += f[i];
    }
    return out;
}

std::string pi_label(long num, long den) {
    if (num == 0) return "0";
    const long g = std::gcd(std::labs(num), den);
    num /= g;
    den /= g;
    const std::string factor = std::labs(num) != 1 ? std::to_string(std::labs(num)) : std::string();
    const std::string below = den != 1 ? fmt::format("/{}", den) : std::string();
    return fmt::format("{}{}π{}", num < 0 ? minus : "", factor, below);
}

std::vector<tick> make_ticks(const axis& a, int target, char decimal) {
    const double lo = std::fmin(a.min, a.max), hi = std::fmax(a.min, a.max);
    if (a.scale == axis_scale::log) return log_ticks(lo, hi, target);
    switch (a.ticks) {
    case tick_kind::pi: return pi_ticks(lo, hi, target);
    case tick_kind::degrees: return degree_ticks(lo, hi, target);
    case tick_kind::automatic: break;
    }
    return linear_ticks(lo, hi, target, decimal);
}

}  // namespace kyvadlo::render
