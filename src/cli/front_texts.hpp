// What `kyvadlo` prints itself for the command lines that only ask for text (the help of every
// command, the version, the scene reference of `explain`): captured from kyvadlo-full and
// kyvadlo-figure when they were built (front_texts.sh), so the same bytes, without loading
// their libraries.
#pragma once

#include <cstddef>
#include <string_view>

namespace kyvadlo::cli {

struct front_text {
    std::string_view args;      // the arguments after argv[0], joined by single spaces
    std::string_view out, err;  // standard output and error, argv[0] written as "@0@"
    int status;
};

extern const front_text front_texts[];
extern const std::size_t front_text_count;

// The captured text for this command line (arguments without spaces of their own), or nullptr.
const front_text* front_text_for(int argc, char** argv);

// Prints t as its executable did, with argv0 for "@0@"; returns its exit status.
int print_front_text(const front_text& t, std::string_view argv0);

}  // namespace kyvadlo::cli
