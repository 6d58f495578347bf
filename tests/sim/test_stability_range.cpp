// Stability over the whole range of the damping (1e-300 to 1e300 1/s, where the discriminant
// c^2/4 - w^2 overflows or underflows unscaled), and labels that agree with the eigenvalues
// printed beside them at critical damping and a few ulps around it.
#include "core/error.hpp"
#include "helpers.hpp"
#include "sim/stability.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <string>

using namespace kyvadlo;
using namespace kyvadlo::test;
using sim::model_kind;

namespace {

using cld = std::complex<long double>;

// The roots of lambda^2 + c lambda + q = 0 (q = w^2 at the bottom, -w^2 at the top) in long
// double, whose range holds c^2 for any double c: the textbook formula, unscaled, with the small
// real root as q over the large one. `a` has the larger real part (or +i).
std::pair<cld, cld> reference_roots(long double c, long double q) {
    const long double disc = c * c / 4 - q;
    if (disc < 0) {
        const long double im = std::sqrt(-disc);
        return {{-c / 2, im}, {-c / 2, -im}};
    }
    const long double big = -c / 2 - std::sqrt(disc);
    return {{q / big, 0}, {big, 0}};
}

// Each part within `rel` of its own size (a real part 1e-300 next to an imaginary part 1 is
// checked to 1e-312, not to 1e-12).
bool parts_close(std::complex<double> z, cld ref, double rel) {
    return std::fabs(z.real() - double(ref.real())) <= rel * std::fabs(double(ref.real())) &&
           std::fabs(z.imag() - double(ref.imag())) <= rel * std::fabs(double(ref.imag()));
}

bool is_real(std::complex<double> z) { return z.imag() == 0.0; }

// The label agrees with the eigenvalues: complex only for a focus (or a centre), distinct real
// for a node or a saddle, one repeated real root for a degenerate node.
void check_label(const sim::equilibrium& e) {
    CAPTURE(e.type);
    CAPTURE(e.eigenvalues[0]);
    CAPTURE(e.eigenvalues[1]);
    const auto a = e.eigenvalues[0], b = e.eigenvalues[1];
    if (e.type.ends_with("focus")) {
        CHECK(a.imag() > 0.0);
        CHECK(b == std::conj(a));
    } else if (e.type.ends_with("degenerate node")) {
        CHECK(is_real(a));
        CHECK(a == b);
        CHECK(a.real() == doctest::Approx(e.jacobian[1][1] / 2).epsilon(1e-15));  // -c/2
    } else if (e.type.ends_with("node") || e.type == "saddle") {
        CHECK(is_real(a));
        CHECK(is_real(b));
        CHECK(a.real() > b.real());
    } else {
        FAIL("unexpected type " << e.type);
    }
}

}  // namespace

TEST_CASE("stability range: c every decade from 1e-300 to 1e300, several g/l: roots to 1e-12") {
    for (double w2 : {1e-6, 1.0, 9.8, 1e6, 1e12}) {
        for (int dec = -300; dec <= 300; ++dec) {
            const double c = std::pow(10.0, dec);
            CAPTURE(w2);
            CAPTURE(c);
            for (auto kind : {model_kind::damped, model_kind::linear_damped}) {
                const auto eqs = sim::equilibria(single(kind, c, 1.0, w2));
                const auto& bottom = eqs[0];
                const auto r = reference_roots(c, w2);
                // Where 2 w is far from c (never within 1e-3 here), to 1e-12 of each part.
                CHECK(bottom.type == (c * c < 4 * w2 ? "stable focus" : "stable node"));
                CHECK(parts_close(bottom.eigenvalues[0], r.first, 1e-12));
                CHECK(parts_close(bottom.eigenvalues[1], r.second, 1e-12));
                check_label(bottom);
                if (kind == model_kind::damped) {
                    const auto& top = eqs[1];
                    CHECK(top.type == "saddle");
                    const auto t = reference_roots(c, -w2);
                    CHECK(parts_close(top.eigenvalues[0], t.first, 1e-12));
                    CHECK(parts_close(top.eigenvalues[1], t.second, 1e-12));
                    check_label(top);
                }
            }
        }
    }
}

TEST_CASE("stability range: the report's c = 1e155: a stable node, -9.8e-155 and -1e155") {
    const auto eqs = sim::equilibria(single(model_kind::damped, 1e155));
    CHECK(eqs[0].type == "stable node");
    CHECK(eqs[0].eigenvalues[0].real() == doctest::Approx(-9.8e-155).epsilon(1e-15));
    CHECK(eqs[0].eigenvalues[1].real() == doctest::Approx(-1e155).epsilon(1e-15));
}

TEST_CASE("stability range: past the slow root's range, c is refused") {
    // g/l = 1e-10: the slow root g/(l c) is 1e-310 at c = 1e300, below the normal doubles.
    CHECK_THROWS_AS(sim::equilibria(single(model_kind::damped, 1e300, 1.0, 1e-10)), value_error);
    CHECK_NOTHROW(sim::equilibria(single(model_kind::damped, 1e290, 1.0, 1e-10)));
}

TEST_CASE("stability range: at c = 2w and a few ulps around it the label agrees with the roots") {
    for (double w2 : {9.8, 1.0, 2.0, 1e-6, 1e12}) {
        const double crit = 2.0 * std::sqrt(w2);
        int focus = 0, degenerate = 0, node = 0;
        double c = crit;
        for (int k = 0; k < 16; ++k) c = std::nextafter(c, 0.0);
        for (int k = -16; k <= 16; ++k, c = std::nextafter(c, 1e300)) {
            CAPTURE(w2);
            CAPTURE(k);
            for (auto kind : {model_kind::damped, model_kind::linear_damped}) {
                const auto eqs = sim::equilibria(single(kind, c, 1.0, w2));
                const auto& bottom = eqs[0];
                check_label(bottom);
                if (bottom.type == "stable degenerate node") {
                    ++degenerate;
                    // Decided within rounding unless the discriminant came out exactly zero.
                    CHECK((bottom.note.starts_with("critically damped within rounding") ||
                           bottom.note == "repeated real eigenvalue (critical damping)"));
                } else if (bottom.type == "stable focus") {
                    ++focus;
                } else {
                    ++node;
                }
            }
        }
        // Within the band the class is not decided by the sign of a rounding error.
        CHECK(degenerate > 0);
        CHECK(focus + node + degenerate == 66);
    }
}

TEST_CASE("stability range: the report's c = 6.260990336999411 and one ulp above: a repeated root") {
    for (double c : {6.260990336999411, std::nextafter(6.260990336999411, 7.0)}) {
        CAPTURE(c);
        const auto eqs = sim::equilibria(single(model_kind::damped, c));
        const auto& bottom = eqs[0];
        CHECK(bottom.type == "stable degenerate node");
        CHECK(bottom.eigenvalues[0] == std::complex<double>(-c / 2, 0.0));
        CHECK(bottom.eigenvalues[1] == bottom.eigenvalues[0]);
        CHECK(bottom.note.starts_with("critically damped within rounding"));
    }
}
