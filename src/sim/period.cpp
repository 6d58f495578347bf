#include "sim/period.hpp"

#include "core/error.hpp"
#include "sim/elliptic.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace kyvadlo::sim {

namespace {

constexpr double pi = std::numbers::pi;

// a = cos(phi0/2), and 1 - a = 2 sin^2(phi0/4) without cancellation.
double one_minus_cos_half(double phi0) {
    const double s = std::sin(0.25 * phi0);
    return 2.0 * s * s;
}

// Small angles: T0 itself.
double ratio_small_angle(double) { return 1.0; }

// Bernoulli (1749), thesis (4.8): the first term of the series with sin x ~ x.
double ratio_bernoulli(double phi0) { return 1.0 + phi0 * phi0 / 16.0; }

// Lima & Arun, Am. J. Phys. 74, 892 (2006), thesis (4.7): T = -T0 ln a / (1 - a).
double ratio_lima_arun(double phi0) {
    const double x = one_minus_cos_half(phi0);
    if (x == 0.0) return 1.0;
    // ln a: log1p(-x) while a is near 1 (x small and exact); past x = 1/2, a = cos(phi0/2) itself,
    // which keeps its relative accuracy near pi where 1 - x cancels (0.6 % off at pi - 2e-15).
    if (x < 0.5) return -std::log1p(-x) / x;
    return -std::log(std::cos(0.5 * phi0)) / x;
}

// Kidd & Fogg, Phys. Teach. 40, 81 (2002): T = T0 / sqrt(cos(phi0/2)).
double ratio_kidd_fogg(double phi0) { return 1.0 / std::sqrt(std::cos(0.5 * phi0)); }

// Ganley, Am. J. Phys. 53, 73 (1985), found again by Parwani, Eur. J. Phys. 25, 37 (2004):
// T = T0 sqrt(F phi0 / sin(F phi0)), F = sqrt(3)/2 (F^2 = 3/4 makes its phi0^2 term the series').
double ratio_ganley(double phi0) {
    const double x = 0.5 * std::numbers::sqrt3 * phi0;
    if (x == 0.0) return 1.0;
    return std::sqrt(x / std::sin(x));
}

// Molina, Phys. Teach. 35, 489 (1997): T = T0 (sin phi0 / phi0)^(-3/8).
double ratio_molina(double phi0) {
    if (phi0 == 0.0) return 1.0;
    return std::pow(std::sin(phi0) / phi0, -0.375);
}

// The AGM of T = T0 / AGM(1, cos(phi0/2)) stopped after one step: T0 / ((1 + a)/2).
double ratio_agm1(double phi0) { return 1.0 / (1.0 - 0.5 * one_minus_cos_half(phi0)); }

// ... and after two steps: T0 / ((a1 + b1)/2), a1 = (1 + a)/2, b1 = sqrt(a).
double ratio_agm2(double phi0) {
    const double a = std::cos(0.5 * phi0);
    return 1.0 / (0.5 * (0.5 * (1.0 + a) + std::sqrt(a)));
}

// Large-amplitude logarithmic asymptote K(k) ~ ln(4/k'), k' = cos(phi0/2)
// (Abramowitz & Stegun 17.3.26): T = (2/pi) T0 ln(4 / cos(phi0/2)).
double ratio_log_asymptote(double phi0) {
    return 2.0 / pi * std::log(4.0 / std::cos(0.5 * phi0));
}

double ratio_series2(double phi0) { return period_ratio_series(phi0, 2); }
double ratio_series3(double phi0) { return period_ratio_series(phi0, 3); }
double ratio_series5(double phi0) { return period_ratio_series(phi0, 5); }
double ratio_series10(double phi0) { return period_ratio_series(phi0, 10); }

constexpr std::array approximations{
    period_approximation{"T0", "T<sub>0</sub>", "small-angle period 2 pi sqrt(l/g), thesis (3.5)",
                         ratio_small_angle},
    period_approximation{"bernoulli", "T<sub>BR</sub>", "Bernoulli 1749, thesis (4.8)",
                         ratio_bernoulli},
    period_approximation{"lima-arun", "T<sub>log</sub>",
                         "Lima & Arun, Am. J. Phys. 74, 892 (2006), thesis (4.7)", ratio_lima_arun},
    period_approximation{"series-2", "series, 2 terms", "series of thesis Sec. 4.3, 2 terms",
                         ratio_series2},
    period_approximation{"series-3", "series, 3 terms", "series of thesis Sec. 4.3, 3 terms",
                         ratio_series3},
    period_approximation{"series-5", "series, 5 terms", "series of thesis Sec. 4.3, 5 terms",
                         ratio_series5},
    period_approximation{"series-10", "series, 10 terms", "series of thesis Sec. 4.3, 10 terms",
                         ratio_series10},
    period_approximation{"kidd-fogg", "T<sub>KF</sub>", "Kidd & Fogg, Phys. Teach. 40, 81 (2002)",
                         ratio_kidd_fogg},
    period_approximation{"ganley", "T<sub>G</sub>",
                         "Ganley, Am. J. Phys. 53, 73 (1985); Parwani, Eur. J. Phys. 25, 37 (2004)",
                         ratio_ganley},
    period_approximation{"molina", "T<sub>M</sub>", "Molina, Phys. Teach. 35, 489 (1997)",
                         ratio_molina},
    period_approximation{"agm-1", "AGM, 1 step", "AGM(1, cos(phi0/2)) cut after one step",
                         ratio_agm1},
    period_approximation{"agm-2", "AGM, 2 steps", "AGM(1, cos(phi0/2)) cut after two steps",
                         ratio_agm2},
    period_approximation{"log-asymptote", "T<sub>ln</sub>",
                         "K(k) ~ ln(4/k'), Abramowitz & Stegun 17.3.26", ratio_log_asymptote},
};

void require_libration_amplitude(double phi0) {
    if (!(std::isfinite(phi0) && std::fabs(phi0) < pi))
        throw value_error("phi0", fmt::format("{}", phi0),
                          "an amplitude with |phi0| < pi rad (180 deg): the double nearest pi, 3.141592653589793, "
                          "stands for pi, where the period is infinite; the largest amplitude is 3.1415926535897927");
}

}  // namespace

double period_small_angle(double l, double g) { return 2.0 * pi * std::sqrt(l / g); }

double period_ratio_exact(double phi0) {
    require_libration_amplitude(phi0);
    // phi0/2 is exact in binary; cosl of it keeps full relative accuracy near pi/2.
    const long double a = std::cos(0.5L * static_cast<long double>(phi0));
    return static_cast<double>(1.0L / agm(1.0L, a));
}

double period_exact(double phi0, double l, double g) {
    return period_small_angle(l, g) * period_ratio_exact(phi0);
}

period_error period_error_of(double phi0, double l, double g) {
    constexpr double eps = std::numeric_limits<double>::epsilon();
    const double T = period_exact(phi0, l, g);
    period_error e;
    // T0 and the AGM in long double: a few roundings of T.
    e.computation = 4.0 * eps * T;
    // T goes as (g/l)^(-1/2): g/l's 1.5 units in the last place move T by 0.75 of them.
    e.inputs = 0.75 * eps * T;
    // The amplitude moved by its last bit either way (up to the top, where T is unbounded).
    double worst = 0.0;
    for (const double sign : {-1.0, 1.0}) {
        const double moved = phi0 + sign * eps * std::fabs(phi0);
        if (!(std::fabs(moved) < pi)) {
            e.bounded = false;
            continue;
        }
        worst = std::fmax(worst, std::fabs(period_exact(moved, l, g) - T));
    }
    e.inputs += worst;
    return e;
}

period_modulus period_modulus_of(double phi0) {
    require_libration_amplitude(phi0);
    const long double h = 0.5L * static_cast<long double>(phi0);
    const long double k = std::fabs(std::sin(h)), kp = std::cos(h);
    const auto [K, Kp, q] = quarter_periods_of(k, kp);
    return {double(k), double(kp), double(K), double(Kp), double(q)};
}

double period_ratio_series(double phi0, int n_terms) {
    const double k2 = std::pow(std::sin(0.5 * phi0), 2);
    double sum = 0.0, coef = 1.0, power = 1.0;  // coef = ((2n-1)!!/(2n)!!)^2
    for (int n = 0; n < n_terms; ++n) {
        if (n > 0) {
            const double r = double(2 * n - 1) / double(2 * n);
            coef *= r * r;
            power *= k2;
        }
        sum += coef * power;
    }
    return sum;
}

std::span<const period_approximation> period_approximations() { return approximations; }

}  // namespace kyvadlo::sim
