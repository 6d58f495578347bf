// The .npy writer against a reader written here from NumPy's format description (version 1.0):
// magic, version, header length, a dict header padded to 64 bytes, little-endian records.
#include "core/error.hpp"
#include "core/npy.hpp"

#include <doctest/doctest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace {

struct npy_table {
    std::string header;
    std::vector<std::string> names;
    std::size_t rows = 0;
    std::vector<double> values;
};

npy_table read_npy(const std::string& b) {
    npy_table t;
    REQUIRE(b.size() >= 10);
    REQUIRE(b.substr(0, 6) == std::string("\x93NUMPY"));
    REQUIRE(b[6] == 1);
    REQUIRE(b[7] == 0);
    const std::size_t len = std::size_t(static_cast<unsigned char>(b[8])) | std::size_t(static_cast<unsigned char>(b[9])) << 8;
    REQUIRE(b.size() >= 10 + len);
    t.header = b.substr(10, len);
    // Names: every "('NAME', '<f8')" of the descr list.
    for (std::size_t at = t.header.find("('"); at != std::string::npos; at = t.header.find("('", at + 1)) {
        const std::size_t end = t.header.find('\'', at + 2);
        REQUIRE(t.header.compare(end, 9, "', '<f8')") == 0);
        t.names.push_back(t.header.substr(at + 2, end - at - 2));
    }
    const std::size_t shape = t.header.find("'shape': (");
    REQUIRE(shape != std::string::npos);
    t.rows = std::stoul(t.header.substr(shape + 10));
    const std::string data = b.substr(10 + len);
    REQUIRE(data.size() == t.rows * t.names.size() * 8);
    for (std::size_t i = 0; i < data.size(); i += 8) {
        std::uint64_t bits = 0;
        for (int k = 7; k >= 0; --k) bits = bits << 8 | static_cast<unsigned char>(data[i + std::size_t(k)]);
        t.values.push_back(std::bit_cast<double>(bits));
    }
    return t;
}

}  // namespace

TEST_CASE("encode_npy: a structured array numpy.load reads, the header padded to 64 bytes") {
    const std::array<std::string_view, 4> cols{"t", "phi", "dphi", "energy"};
    const std::vector<double> v{0.0, 1.0, -0.0, -5.294962597507770, 0.01, 0.9995876974208194, std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::denorm_min()};
    const std::string bytes = kyvadlo::encode_npy(cols, v);
    const auto t = read_npy(bytes);
    CHECK(t.names == std::vector<std::string>{"t", "phi", "dphi", "energy"});
    CHECK(t.rows == 2);
    CHECK((10 + t.header.size()) % 64 == 0);
    CHECK(t.header.back() == '\n');
    CHECK(t.header.find("'fortran_order': False") != std::string::npos);
    CHECK(t.header.find("'shape': (2,)") != std::string::npos);
    REQUIRE(t.values.size() == v.size());
    for (std::size_t i = 0; i < v.size(); ++i) CHECK(std::bit_cast<std::uint64_t>(t.values[i]) == std::bit_cast<std::uint64_t>(v[i]));
    CHECK(std::signbit(t.values[2]));
}

TEST_CASE("encode_npy: six columns, many rows, and what it refuses") {
    const std::array<std::string_view, 6> cols{"t", "phi", "dphi", "gamma", "dgamma", "energy"};
    std::vector<double> v;
    for (int i = 0; i < 6 * 1000; ++i) v.push_back(std::sin(i * 0.37) * 1e3);
    const auto t = read_npy(kyvadlo::encode_npy(cols, v));
    CHECK(t.rows == 1000);
    CHECK(t.names.size() == 6);
    CHECK((10 + t.header.size()) % 64 == 0);
    CHECK(t.values == v);
    const std::array<std::string_view, 2> bad{"a'b", "c"};
    CHECK_THROWS_AS((void)kyvadlo::encode_npy(bad, std::vector<double>{1, 2}), kyvadlo::error);
    CHECK_THROWS_AS((void)kyvadlo::encode_npy(cols, std::vector<double>{1, 2, 3}), kyvadlo::error);
}
