#include "render/ticks.hpp"

#include <algorithm>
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

// The fewest decimals (at most `most`) that write v to a millionth of `step`: 12.5 one, 15 none.
int needed_decimals(double v, double step, int most) {
    for (int d = 0; d < most; ++d) {
        const double p = std::pow(10.0, d);
        if (std::fabs(v * p - std::round(v * p)) / p <= 1e-6 * step) return d;
    }
    return most;
}

// A number label: as few decimals as it needs up to those of the step, or `fixed` (>= 0).
std::string number_label(double v, double step, int fixed, char decimal) {
    const double e = std::floor(std::log10(step) + 1e-9);
    const int most = std::clamp(int(-e) + 3, 0, 15);
    return format_tick_number(v, fixed >= 0 ? fixed : needed_decimals(v, step, most), decimal);
}

std::vector<tick> linear_ticks(double lo, double hi, int target, char decimal, int fixed) {
    std::vector<tick> t;
    const double step = nice_step(hi - lo, target);
    const long first = long(std::ceil(lo / step - 1e-9)), last = long(std::floor(hi / step + 1e-9));
    for (long k = first; k <= last; ++k) {
        const double v = double(k) * step;
        t.push_back({v, number_label(v, step, fixed, decimal), true});
    }
    return t;
}

// v as k π / d with d up to 12, for a π label; false when it is none of them.
bool as_pi_fraction(double v, long& k, long& d) {
    for (d = 1; d <= 12; ++d) {
        const double q = v * double(d) / pi;
        k = std::lround(q);
        if (std::fabs(q - double(k)) < 1e-6) return true;
    }
    return false;
}

// The label of a tick the scene placed itself, in the axis's kind of labels.
// (`fixed` decimals apply to plain numbers only.)
std::string rule_label(double v, double step, tick_kind kind, int fixed, char decimal) {
    if (kind == tick_kind::degrees) {
        const double deg = v * 180.0 / pi;
        return fmt::format("{}°", number_label(deg, step > 0 ? step * 180.0 / pi : 1.0, -1, decimal));
    }
    long k = 0, d = 1;
    if (kind == tick_kind::pi && as_pi_fraction(v, k, d)) return pi_label(k, d);
    return number_label(v, step > 0 ? step : std::max(std::fabs(v), 1e-300), fixed, decimal);
}

// The ticks of a scene's rule: its values or its step's multiples in [lo, hi], labelled, and its
// minor ticks between each two.
std::vector<tick> rule_ticks(const axis& a, double lo, double hi, char decimal, int fixed) {
    std::vector<double> at;
    if (!a.rule.values.empty()) {
        for (double v : a.rule.values)
            if (v >= lo - 1e-9 * (hi - lo) && v <= hi + 1e-9 * (hi - lo)) at.push_back(v);
        std::sort(at.begin(), at.end());
    } else {
        // At most 500 major ticks, whatever the range fitted to the curves.
        double step = a.rule.step;
        while ((hi - lo) / step > 500) step *= 10;
        const long first = long(std::ceil(lo / step - 1e-9)), last = long(std::floor(hi / step + 1e-9));
        for (long k = first; k <= last; ++k) at.push_back(double(k) * step);
    }
    std::vector<tick> t;
    for (std::size_t i = 0; i < at.size(); ++i) {
        const double gap = i + 1 < at.size() ? at[i + 1] - at[i] : i > 0 ? at[i] - at[i - 1] : 0;
        const double step = a.rule.step > 0 ? a.rule.step : gap;
        t.push_back({at[i], rule_label(at[i], step, a.ticks, fixed, decimal), true});
        if (i + 1 < at.size() && a.scale == axis_scale::linear)
            for (int m = 1; m <= a.rule.minor; ++m) t.push_back({at[i] + gap * m / (a.rule.minor + 1), "", false});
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

std::vector<tick> make_ticks(const axis& a, int target, char decimal, int decimals) {
    const double lo = std::fmin(a.min, a.max), hi = std::fmax(a.min, a.max);
    if (!a.rule.values.empty() || a.rule.step > 0) return rule_ticks(a, lo, hi, decimal, decimals);
    if (a.scale == axis_scale::log) return log_ticks(lo, hi, target);
    switch (a.ticks) {
    case tick_kind::pi: return pi_ticks(lo, hi, target);
    case tick_kind::degrees: return degree_ticks(lo, hi, target);
    case tick_kind::automatic: break;
    }
    return linear_ticks(lo, hi, target, decimal, decimals);
}

}  // namespace kyvadlo::render
