#include "core/error.hpp"
#include "core/units.hpp"

#include <doctest/doctest.h>

#include <numbers>

using kyvadlo::parse_quantity;
using kyvadlo::quantity;

TEST_CASE("units: angles in rad, deg and multiples of pi") {
    const double pi = std::numbers::pi;
    CHECK(parse_quantity("2.9", quantity::angle) == 2.9);
    CHECK(parse_quantity("2.9rad", quantity::angle) == 2.9);
    CHECK(parse_quantity("180deg", quantity::angle) == doctest::Approx(pi).epsilon(1e-15));
    CHECK(parse_quantity("170 deg", quantity::angle) == doctest::Approx(170 * pi / 180).epsilon(1e-15));
    CHECK(parse_quantity("90°", quantity::angle) == doctest::Approx(pi / 2).epsilon(1e-15));
    CHECK(parse_quantity("pi", quantity::angle) == pi);
    CHECK(parse_quantity("-pi/2", quantity::angle) == -pi / 2);
    CHECK(parse_quantity("3pi", quantity::angle) == 3 * pi);
    CHECK(parse_quantity("-2pi", quantity::angle) == -2 * pi);
}

TEST_CASE("units: other quantities") {
    CHECK(parse_quantity("15cm", quantity::length) == doctest::Approx(0.15).epsilon(1e-15));
    CHECK(parse_quantity("2", quantity::length) == 2.0);
    CHECK(parse_quantity("90deg/s", quantity::angular_velocity) ==
          doctest::Approx(std::numbers::pi / 2).epsilon(1e-15));
    CHECK(parse_quantity("500ms", quantity::time) == doctest::Approx(0.5));
    CHECK(parse_quantity("9.81m/s^2", quantity::acceleration) == 9.81);
    CHECK(parse_quantity("250g", quantity::mass) == doctest::Approx(0.25));
    CHECK(parse_quantity("1e-10", quantity::plain) == 1e-10);
    // A rate (the damping c) as physicists write it.
    for (const char* c : {"0.4", "0.4 1/s", "0.4/s", "0.4 /s", "0.4 s^-1"}) {
        CAPTURE(c);
        CHECK(parse_quantity(c, quantity::rate) == 0.4);
    }
}

TEST_CASE("units: bad values are refused with the allowed units") {
    CHECK_THROWS_AS(parse_quantity("", quantity::angle), kyvadlo::usage_error);
    CHECK_THROWS_AS(parse_quantity("abc", quantity::angle), kyvadlo::usage_error);
    CHECK_THROWS_AS(parse_quantity("10 furlongs", quantity::length), kyvadlo::usage_error);
    CHECK_THROWS_AS(parse_quantity("15cm", quantity::angle), kyvadlo::usage_error);
    CHECK_THROWS_AS(parse_quantity("nan", quantity::angle), kyvadlo::usage_error);
    CHECK_THROWS_AS(parse_quantity("inf", quantity::length), kyvadlo::usage_error);
    CHECK_THROWS_AS(parse_quantity("pi/0", quantity::angle), kyvadlo::usage_error);
    CHECK_THROWS_AS(parse_quantity("3deg", quantity::plain), kyvadlo::usage_error);
    try {
        parse_quantity("12 parsecs", quantity::angle);
        FAIL("no error");
    } catch (const kyvadlo::usage_error& e) {
        const std::string msg = e.what();
        CHECK(msg.find("parsecs") != std::string::npos);
        CHECK(msg.find("deg") != std::string::npos);
    }
}
