#include "core/npy.hpp"

#include "core/error.hpp"

#include <bit>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

namespace kyvadlo {

std::string encode_npy(std::span<const std::string_view> columns, std::span<const double> values) {
    if (columns.empty() || values.size() % columns.size() != 0)
        throw error(fmt::format("encode_npy: {} values do not fill rows of {} columns", values.size(), columns.size()));
    std::string descr;
    for (const auto c : columns) {
        if (c.empty() || c.find_first_of("'\"\\") != std::string_view::npos)
            throw error(fmt::format("encode_npy: column name '{}' cannot be written", c));
        descr += fmt::format("('{}', '<f8'), ", c);
    }
    std::string header = fmt::format("{{'descr': [{}], 'fortran_order': False, 'shape': ({},), }}", descr.substr(0, descr.size() - 2),
                                     values.size() / columns.size());
    // Magic (6), version (2) and length (2) then the header, padded with spaces and ended by a
    // newline so that the data starts at a multiple of 64 bytes, as the format asks.
    const std::size_t unpadded = 10 + header.size() + 1;
    header.append((64 - unpadded % 64) % 64, ' ');
    header += '\n';
    if (header.size() > 65535) throw error("encode_npy: too many columns for a version 1.0 header");
    std::string out("\x93NUMPY\x01\x00", 8);
    out += char(header.size() & 0xff);
    out += char(header.size() >> 8);
    out += header;
    const std::size_t start = out.size();
    out.resize(start + values.size() * 8);
    char* p = out.data() + start;
    for (const double v : values) {
        auto bits = std::bit_cast<std::uint64_t>(v);
        for (int b = 0; b < 8; ++b, bits >>= 8) *p++ = char(bits & 0xff);  // little-endian on any host
    }
    return out;
}

}  // namespace kyvadlo
