#include "cli/front_texts.hpp"

#include <cstdio>
#include <string>

namespace kyvadlo::cli {

const front_text* front_text_for(int argc, char** argv) {
    std::string args;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a(argv[i]);
        // An argument with a space (or none at all) is not one of the captured lines.
        if (a.empty() || a.find_first_of(" \t\n") != std::string_view::npos) return nullptr;
        if (i > 1) args += ' ';
        args += a;
    }
    for (std::size_t k = 0; k < front_text_count; ++k)
        if (front_texts[k].args == args) return &front_texts[k];
    return nullptr;
}

namespace {
void put(std::string_view text, std::string_view argv0, std::FILE* to) {
    for (std::size_t at = 0;;) {
        const std::size_t mark = text.find("@0@", at);
        const std::string_view piece = text.substr(at, mark == std::string_view::npos ? std::string_view::npos : mark - at);
        std::fwrite(piece.data(), 1, piece.size(), to);
        if (mark == std::string_view::npos) break;
        std::fwrite(argv0.data(), 1, argv0.size(), to);
        at = mark + 3;
    }
}
}  // namespace

int print_front_text(const front_text& t, std::string_view argv0) {
    put(t.out, argv0, stdout);
    put(t.err, argv0, stderr);
    if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
        std::fprintf(stderr, "kyvadlo: failed: cannot write to standard output\n");
        return 1;
    }
    return t.status;
}

}  // namespace kyvadlo::cli
