// The words of scene files for a fuzzer's dictionary (libFuzzer's -dict= format), generated from
// the same declarations as `kyvadlo explain`: every table header, key, choice, kind and unit.
#pragma once

#include <string>

namespace kyvadlo::scene {

// One entry a line, `wN="..."`, sorted and without repeats; bytes outside printable ASCII, `"`
// and `\` escaped as libFuzzer reads them (\xNN, \", \\).
std::string fuzz_dictionary();

}  // namespace kyvadlo::scene
