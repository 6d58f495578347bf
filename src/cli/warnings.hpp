// Warnings on stderr ("kyvadlo: warning: FILE:LINE:COLUMN: ..."), counted, so that --strict can
// end a render, a gallery or a batch compare with exit status 1 when there were any (for CI).
#pragma once

#include <cstddef>
#include <string>

namespace kyvadlo::cli {

void print_warning(const std::string& w);
// With `strict` and a warning printed: says so and sets exit status 1 (the outputs are written).
void finish_strict(bool strict);

}  // namespace kyvadlo::cli
