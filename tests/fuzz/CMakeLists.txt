# libFuzzer targets (configure with the `fuzz` preset; run them with scripts/fuzz.sh).
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE kyvadlo_scene kyvadlo_options)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_scene PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
