#include "core/quote.hpp"

#include <fmt/format.h>

namespace kyvadlo {

namespace {

// The length of the UTF-8 sequence at s[i] (1 to 4), or 0 when it is not one (overlong,
// surrogate, past U+10FFFF, cut short).
std::size_t utf8_length(std::string_view s, std::size_t i, char32_t& cp) {
    const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = b(i);
    std::size_t n = 0;
    if (c >= 0xc2 && c <= 0xdf) n = 2, cp = c & 0x1f;
    else if (c >= 0xe0 && c <= 0xef) n = 3, cp = c & 0x0f;
    else if (c >= 0xf0 && c <= 0xf4) n = 4, cp = c & 0x07;
    else return 0;
    if (i + n > s.size()) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((b(i + k) & 0xc0) != 0x80) return 0;
        cp = (cp << 6) | (b(i + k) & 0x3f);
    }
    if ((n == 3 && (cp < 0x800 || (cp >= 0xd800 && cp <= 0xdfff))) || (n == 4 && (cp < 0x10000 || cp > 0x10ffff))) return 0;
    return n;
}

std::string escaped(std::string_view s, std::size_t max, bool keep_newlines) {
    std::string out;
    std::size_t i = 0;
    while (i < s.size() && i < max) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == '\n' && keep_newlines) {
            out += '\n';
            ++i;
        } else if (c < 0x20 || c == 0x7f) {
            out += fmt::format("\\x{:02x}", unsigned(c));
            ++i;
        } else if (c < 0x80) {
            out += char(c);
            ++i;
        } else {
            char32_t cp = 0;
            const std::size_t n = utf8_length(s, i, cp);
            if (n == 0) {
                out += fmt::format("\\x{:02x}", unsigned(c));
                ++i;
            } else {
                if (i + n > max) break;  // a character is kept whole or not at all
                if (cp <= 0x9f) out += fmt::format("\\u{:04x}", unsigned(cp));
                else out.append(s.substr(i, n));
                i += n;
            }
        }
    }
    if (i < s.size()) out += "...";
    return out;
}

}  // namespace

std::string quote_input(std::string_view s, std::size_t max) { return escaped(s, max, false); }

std::string terminal_safe(std::string_view message) { return escaped(message, message.size(), true); }

}  // namespace kyvadlo
