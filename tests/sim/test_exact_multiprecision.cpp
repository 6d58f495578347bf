// The simple pendulum's closed form against a 50-digit evaluation (Boost.Multiprecision with
// Boost.Math's Jacobi functions): exact to rounding, sample by sample and when stepping
// between equally spaced samples by the addition theorems.
#include "helpers.hpp"
#include "sim/exact_simple.hpp"
#include "sim/simulate.hpp"

#include <doctest/doctest.h>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

using namespace kyvadlo;
using mp = boost::multiprecision::cpp_bin_float_50;

TEST_CASE("exact: the closed form is within 4 ulp of the amplitude of a 50-digit evaluation, sampled one by one and stepped") {
    for (double a : {10.0, 90.0, 170.0, 179.99}) {
        CAPTURE(a);
        const double phi0 = a * std::numbers::pi / 180, w2 = 9.8;
        // Released from rest at phi0: phi = 2 asin(k sn(w t + K | k)), k = sin(phi0 / 2).
        const mp w = boost::multiprecision::sqrt(mp(w2)), k = boost::multiprecision::sin(mp(phi0) / 2);
        const mp big_k = boost::math::ellint_1(k);
        const sim::simple_exact ex(w2, phi0, 0);
        const auto ts = sim::sample_times(10 * 2.007, 301);
        const auto stepped = ex.at(std::span<const double>(ts));
        double worst_direct = 0, worst_stepped = 0;
        for (std::size_t i = 0; i < ts.size(); ++i) {
            const mp phi = 2 * boost::multiprecision::asin(k * boost::math::jacobi_sn(k, w * mp(ts[i]) + big_k));
            // In units of the last place of the amplitude (the angle's scale; near a zero
            // crossing the angle's own ulp would ask for more than double can hold).
            const double ulp = std::nextafter(phi0, 10.0) - phi0;
            worst_direct = std::max(worst_direct, std::fabs(double(mp(ex.at(ts[i])[0]) - phi)) / ulp);
            worst_stepped = std::max(worst_stepped, std::fabs(double(mp(stepped[i][0]) - phi)) / ulp);
        }
        MESSAGE("amplitude ", a, " deg: largest error ", worst_direct, " ulp one by one, ", worst_stepped, " ulp stepped");
        CHECK(worst_direct <= 4);
        CHECK(worst_stepped <= 4);
    }
}

TEST_CASE("exact: stepping between samples agrees with one-by-one evaluation, coarse and fine, libration and rotation") {
    const double deg = std::numbers::pi / 180;
    for (const auto& [phi0, v0] : std::vector<std::pair<double, double>>{
             {10 * deg, 0}, {90 * deg, 0}, {170 * deg, 0}, {179.99 * deg, 0}, {0, 2.5 * std::sqrt(9.8)}, {1, -7.0}, {0, 6.2610}}) {
        const sim::simple_exact ex(9.8, phi0, v0);
        for (std::size_t n : {40, 301, 1000, 5000})
            for (double t_end : {2.0, 20.0, 126.0}) {
                CAPTURE(phi0);
                CAPTURE(v0);
                CAPTURE(n);
                CAPTURE(t_end);
                const auto d = test::stepped_vs_direct(ex, sim::sample_times(t_end, n));
                CHECK(d.worst <= 16 * std::numeric_limits<double>::epsilon() * d.scale);
            }
    }
}
