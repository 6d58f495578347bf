// Quoting input in messages. A scene, a style, a manifest or a file name may hold terminal
// escapes (ESC, BEL, CSI): printed as they are, they would drive the user's terminal. Every
// message that quotes input quotes it through `quote_input`, and every message is printed through
// `terminal_safe`, so no control byte reaches a terminal or a report.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace kyvadlo {

// `s` with every control character written as an escape: C0 bytes and DEL as `\x1b`, C1
// characters (U+0080 to U+009F) as `\u009b`, bytes that are not UTF-8 as `\xff`. Other UTF-8
// (Czech letters, Greek) stays. At most `max` bytes of `s` are kept; "..." marks a cut.
std::string quote_input(std::string_view s, std::size_t max = 200);

// A whole message for a terminal or a report: the escapes of `quote_input`, newlines kept, no cut.
std::string terminal_safe(std::string_view message);

}  // namespace kyvadlo
