# libFuzzer targets (configure with the `fuzz` preset; run them with scripts/fuzz.sh, or longer
# with scripts/fuzz-nightly.sh).
foreach(target fuzz_scene fuzz_render fuzz_images)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(fuzz_scene PRIVATE kyvadlo_scene_composition kyvadlo_options)
target_link_libraries(fuzz_render PRIVATE kyvadlo_scene_video kyvadlo_options)
target_link_libraries(fuzz_images PRIVATE kyvadlo_compare kyvadlo_options)
# The dictionary of scene-file words, written from the declarations at each run.
add_executable(fuzz_scene_dict scene_dict.cpp)
target_link_libraries(fuzz_scene_dict PRIVATE kyvadlo_scene_composition kyvadlo_options)
