// Quoting input in messages: control characters escaped, other UTF-8 kept, long quotes cut
// between characters.
#include "core/quote.hpp"

#include <doctest/doctest.h>

#include <string>

using kyvadlo::quote_input;
using kyvadlo::terminal_safe;

TEST_CASE("quote_input escapes C0, DEL, C1 and bytes that are not UTF-8") {
    CHECK(quote_input("\x1b[31mred\x07") == "\\x1b[31mred\\x07");
    CHECK(quote_input(std::string("a\0b", 3)) == "a\\x00b");
    CHECK(quote_input("\x7f\t\r\n") == "\\x7f\\x09\\x0d\\x0a");
    CHECK(quote_input("\xc2\x9b" "31m") == "\\u009b31m");  // CSI as a C1 character
    CHECK(quote_input("\xff\xc0\xaf") == "\\xff\\xc0\\xaf");  // not UTF-8, an overlong '/'
    CHECK(quote_input("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // a surrogate
    CHECK(quote_input("φ̇ žluťoučký") == "φ̇ žluťoučký");
}

TEST_CASE("quote_input cuts a long quote between characters") {
    CHECK(quote_input(std::string(300, 'x')) == std::string(200, 'x') + "...");
    CHECK(quote_input("abcdef", 3) == "abc...");
    CHECK(quote_input("ab\xc5\xbe", 3) == "ab...");  // ž is kept whole or not at all
    CHECK(quote_input("abc", 3) == "abc");
}

TEST_CASE("terminal_safe keeps newlines and escapes the rest") {
    CHECK(terminal_safe("line 1\nline \x1b]0;t\x07 2\n") == "line 1\nline \\x1b]0;t\\x07 2\n");
    CHECK(terminal_safe(std::string(5000, 'y')) == std::string(5000, 'y'));
}
