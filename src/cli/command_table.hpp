// Which executable runs each command: `kyvadlo` runs the simulation commands itself and hands
// every other command line, unchanged, to the smallest executable that links what it needs.
// The one list of commands; each executable registers the groups it links (commands.hpp).
#pragma once

#include <string_view>

namespace kyvadlo::cli {

enum class executable {
    front,   // kyvadlo: the simulation stage only (and list, which reads folder names)
    figure,  // kyvadlo-figure: the scene and drawing stages (no libav*, librsvg, poppler)
    full,    // kyvadlo-full: every stage
};

struct command_home {
    std::string_view name;
    executable runs_in;
};

inline constexpr command_home command_homes[] = {
    {"period", executable::front},   {"simulate", executable::front}, {"spectrum", executable::front},
    {"stability", executable::front}, {"render", executable::figure}, {"gallery", executable::figure},
    {"list", executable::front},    {"explain", executable::figure}, {"merge", executable::full},
    {"compare", executable::full},   {"lyapunov", executable::full},  {"flipmap", executable::full},
    {"bifurcation", executable::full}, {"bench", executable::full},
};

// A command line's executable by its first word; anything else (--help, a mistyped command)
// goes to kyvadlo-full, whose parser knows every command and says what is allowed.
constexpr executable home_of(std::string_view command) {
    for (const auto& c : command_homes)
        if (c.name == command) return c.runs_in;
    return executable::full;
}

}  // namespace kyvadlo::cli
