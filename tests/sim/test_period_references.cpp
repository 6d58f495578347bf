// Every period approximation against its published formula evaluated at 50 digits (mpmath) at
// the same double amplitude, from 1e-8 rad to the double just below pi: the stored references
// of tests/sim/data/period_approximations.csv, made by the script beside it.
#include "sim/period.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace kyvadlo;

namespace {

struct reference {
    std::string name;
    double phi0, ratio;
};

std::vector<reference> read_references() {
    std::ifstream in(KYVADLO_SOURCE_DIR "/tests/sim/data/period_approximations.csv");
    REQUIRE(in);
    std::string line;
    std::getline(in, line);
    REQUIRE(line == "name,phi0,ratio");
    std::vector<reference> out;
    while (std::getline(in, line)) {
        std::istringstream row(line);
        std::string name, phi0, ratio;
        std::getline(row, name, ',');
        std::getline(row, phi0, ',');
        std::getline(row, ratio);
        out.push_back({name, std::stod(phi0), std::stod(ratio)});
    }
    return out;
}

}  // namespace

TEST_CASE("period approximations: within 1e-13 of their formulas at 50 digits, up to pi - 1 ulp") {
    const auto refs = read_references();
    std::map<std::string, int> checked;
    for (const auto& r : refs) {
        CAPTURE(r.name);
        CAPTURE(r.phi0);
        const sim::period_approximation* ap = nullptr;
        for (const auto& a : sim::period_approximations())
            if (a.name == r.name) ap = &a;
        REQUIRE(ap != nullptr);
        const double got = ap->ratio(r.phi0);
        CAPTURE(got);
        CAPTURE(r.ratio);
        CHECK(std::fabs(got - r.ratio) <= 1e-13 * r.ratio);
        ++checked[r.name];
    }
    // Every approximation has its sweep, the double just below pi included.
    CHECK(checked.size() == sim::period_approximations().size());
    for (const auto& [name, n] : checked) CHECK(n >= 30);
    bool has_last = false;
    for (const auto& r : refs) has_last |= r.phi0 == std::nextafter(std::numbers::pi, 0.0);
    CHECK(has_last);
}
