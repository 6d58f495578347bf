// Prints the fuzzer's dictionary of scene-file words (scene::fuzz_dictionary), for -dict=.
#include "scene/fuzz_dictionary.hpp"

#include <iostream>

int main() {
    std::cout << kyvadlo::scene::fuzz_dictionary();
    return std::cout ? 0 : 1;
}
