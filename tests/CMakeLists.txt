find_package(doctest REQUIRED)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Pinned fonts: every test renders through the project's own fontconfig file.
set(KYVADLO_FONT_CACHE ${CMAKE_CURRENT_BINARY_DIR}/fontconfig-cache)
configure_file(fonts/fonts.conf.in ${CMAKE_CURRENT_BINARY_DIR}/fonts.conf @ONLY)
set(KYVADLO_TEST_ENV "FONTCONFIG_FILE=${CMAKE_CURRENT_BINARY_DIR}/fonts.conf")
# The suite built with the sanitizers runs the long enumerations on every second case (each
# sanitized process starts slowly); the plain build runs every case.
if(KYVADLO_SANITIZE)
  list(APPEND KYVADLO_TEST_ENV "KYVADLO_TEST_SANITIZED=1")
endif()

# doctest's main, compiled once for the four test executables.
add_library(kyvadlo_test_main OBJECT main.cpp)
target_link_libraries(kyvadlo_test_main PRIVATE doctest::doctest kyvadlo_options)

# kyvadlo_script_test(NAME SCRIPT [COST SECONDS]): a bash or Python script of tests/, run from
# the source tree with $KYVADLO and the pinned fonts. COST, the script's usual seconds, lets
# ctest start the long scripts first so that they do not end the run alone on one core.
function(kyvadlo_script_test name script)
  cmake_parse_arguments(arg "" "COST" "" ${ARGN})
  set(run bash)
  if(script MATCHES "[.]py$")
    set(run ${Python3_EXECUTABLE})
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E env KYVADLO=$<TARGET_FILE:kyvadlo> ${KYVADLO_TEST_ENV}
           ${run} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  if(arg_COST)
    set_tests_properties(${name} PROPERTIES COST ${arg_COST})
  endif()
endfunction()

add_executable(kyvadlo_sim_tests
  $<TARGET_OBJECTS:kyvadlo_test_main>
  core/test_units.cpp
  sim/test_linear.cpp
  sim/test_energy_above_minimum.cpp
  sim/test_simple_exact.cpp
  sim/test_exact_multiprecision.cpp
  sim/test_closed_form_hard.cpp
  sim/test_exact_series.cpp
  sim/test_spectrum.cpp
  sim/test_spectrum_lines.cpp
  sim/test_period.cpp
  sim/test_period_references.cpp
  sim/test_integrate.cpp
  sim/test_dop853.cpp
  sim/test_dopri5.cpp
  sim/test_rosenbrock4.cpp
  sim/test_long_runs.cpp
  sim/test_double.cpp
  sim/test_stability.cpp
  sim/test_stability_range.cpp
  sim/test_ranges.cpp
  sim/test_chaos.cpp
  sim/test_driven.cpp
  sim/test_linear_driven.cpp
  sim/test_drive_steps.cpp
  core/test_npy.cpp
  core/test_atomic_file.cpp
  sim/test_motion_states.cpp)
target_link_libraries(kyvadlo_sim_tests PRIVATE kyvadlo_sim doctest::doctest kyvadlo_options)
# Stored references (tests/sim/data) are read from the source tree.
target_compile_definitions(kyvadlo_sim_tests PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

include(doctest)
doctest_discover_tests(kyvadlo_sim_tests)

add_executable(kyvadlo_render_tests
  $<TARGET_OBJECTS:kyvadlo_test_main>
  render/test_contour.cpp
  render/test_raster_lines.cpp
  render/test_raster_squares.cpp
  render/test_tile_damage.cpp
  render/test_surface.cpp
  render/test_ticks.cpp
  render/test_coverage.cpp
  core/test_huge_pages.cpp
  core/test_quote.cpp
  compare/test_metrics.cpp)
target_link_libraries(kyvadlo_render_tests PRIVATE kyvadlo_render kyvadlo_compare doctest::doctest kyvadlo_options)
target_compile_definitions(kyvadlo_render_tests PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(kyvadlo_render_tests PROPERTIES ENVIRONMENT ${KYVADLO_TEST_ENV})

# The scene stage: the parser and the key declarations it reads.
add_executable(kyvadlo_scene_tests
  $<TARGET_OBJECTS:kyvadlo_test_main>
  scene/test_scene_parse.cpp
  scene/test_overrides.cpp
  scene/test_plan.cpp
  scene/test_scene_keys.cpp
  scene/test_declared_defaults.cpp
  scene/test_fuzz_dictionary.cpp
  scene/test_axes_capability.cpp
  scene/test_bounded_input.cpp
  scene/test_series_panels.cpp
  scene/test_axis_units.cpp
  scene/test_figure_styles.cpp
  scene/test_spectrum_panel.cpp
  scene/test_series_cycle.cpp
  scene/test_timeline.cpp
  scene/test_page_text_parse.cpp
  scene/test_chaos_axes.cpp
  scene/test_error_contexts.cpp
  scene/test_route_to_chaos.cpp)
target_link_libraries(kyvadlo_scene_tests PRIVATE kyvadlo_scene_video doctest::doctest kyvadlo_options)
target_compile_definitions(kyvadlo_scene_tests PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(kyvadlo_scene_tests PROPERTIES ENVIRONMENT ${KYVADLO_TEST_ENV})

# The command line, end to end: exit codes, formats, messages.
kyvadlo_script_test(cli cli/test_cli.sh COST 16)

# A figure's decimal separator by language (test_decimal.sh), warnings about starts off the axes
# (test_warnings.sh), the numbers of spectrum, period and lyapunov (test_numbers.sh), and
# extreme parameters refused or computed (test_ranges.sh), the driven pendulum (test_driven.sh).
foreach(name decimal warnings numbers driven)
  kyvadlo_script_test(${name} cli/test_${name}.sh)
endforeach()
kyvadlo_script_test(ranges cli/test_ranges.sh COST 10)

kyvadlo_script_test(faults cli/test_faults.sh COST 13)

kyvadlo_script_test(simulate-output cli/test_simulate_output.sh)

# Teaching scene 9 rendered whole and read back (test_route_to_chaos.sh).
kyvadlo_script_test(route-to-chaos cli/test_route_to_chaos.sh)

kyvadlo_script_test(data-panel cli/test_data_panel.sh)

# Legends and page texts that cover what is drawn (warnings, --strict), units of data columns.
kyvadlo_script_test(overlaps cli/test_overlaps.sh)

# kyvadlo bench accuracy's work-precision diagram as a scene, rendered again by kyvadlo render.
kyvadlo_script_test(work-precision cli/test_work_precision.sh)

# Every numeric option of the computing commands at a double's extremes: a result, a refusal or
# a failure that says why, and never nan, inf or an internal error.
kyvadlo_script_test(numeric-extremes cli/test_numeric_extremes.py COST 35)

# --set KEY=VALUE on every command that reads scenes, shards and merge included.
kyvadlo_script_test(set cli/test_set.sh)

# render --plan: the timeline and the estimate, nothing drawn.
kyvadlo_script_test(plan cli/test_plan.sh)

kyvadlo_script_test(shards cli/test_shards.sh COST 9)
# GIF and animated WebP: render, threads, shards and merge, refusals.
kyvadlo_script_test(cli-image-animations cli/test_image_animations.sh COST 8)

# Where outputs land (links, devices, FIFOs, PID namespaces, full disks) and how signals end a run.
kyvadlo_script_test(files cli/test_files.sh)

# Which libraries each command loads: the figure commands none of libav, librsvg or poppler.
kyvadlo_script_test(startup cli/test_startup.sh)

kyvadlo_script_test(signals cli/test_signals.sh COST 32)
if(KYVADLO_SANITIZE)
  # An interrupted run exits from the middle of its work, fontconfig's caches half built, which
  # LeakSanitizer reports through frames it does not match to tests/lsan.supp. What this test
  # checks is the exit and the outputs; leaks are checked on every complete run of the suite
  # and under valgrind.
  set_tests_properties(signals PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# The encoder, yuv and pipeline, and the scene's animations, which are read back through libav
# (their tests live with the scene stage they test, in tests/scene/).
add_executable(kyvadlo_video_tests $<TARGET_OBJECTS:kyvadlo_test_main> video/test_encoder.cpp video/test_yuv.cpp video/test_pipeline.cpp video/test_image_animation.cpp
  scene/test_animation.cpp scene/test_video_timing.cpp scene/test_frame_layout.cpp)
target_link_libraries(kyvadlo_video_tests PRIVATE kyvadlo_scene_video kyvadlo_compare kyvadlo_video PkgConfig::LIBAV PkgConfig::LIBWEBP doctest::doctest kyvadlo_options)
target_compile_definitions(kyvadlo_video_tests PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(kyvadlo_video_tests PROPERTIES ENVIRONMENT ${KYVADLO_TEST_ENV})

# Image regression: every scene in scenes/ against its reference PNG (frozen test style, 50 dpi),
# strictly: 1 level per channel, 0 pixels over it. A failure prints the path of the
# expected | difference | actual image in test-output/. KYVADLO_UPDATE_REFERENCES=1 rewrites the
# references, and that run still fails.
file(GLOB KYVADLO_SCENES ${PROJECT_SOURCE_DIR}/scenes/*/*.toml)
foreach(scene ${KYVADLO_SCENES})
  get_filename_component(name ${scene} NAME_WE)
  add_test(NAME reference/${name}
           COMMAND $<TARGET_FILE:kyvadlo> compare --scenes ${scene}
                   --references ${CMAKE_CURRENT_SOURCE_DIR}/references
                   -o ${CMAKE_BINARY_DIR}/test-output --threshold 1 --max-pixels 0 --dpi 50)
  set_tests_properties(reference/${name} PROPERTIES ENVIRONMENT "${KYVADLO_TEST_ENV}")
endforeach()

# The suite notices a deliberate change, and every scene gives the same bytes across runs and
# thread counts. Bytes are the plain build's to compare: under the sanitizers the reference tests
# above already render every scene on every core.
kyvadlo_script_test(reference-catches-a-change references/test_catches_change.sh)
if(NOT KYVADLO_SANITIZE)
  kyvadlo_script_test(determinism references/test_determinism.sh COST 46)
endif()

# raster_squares builds without SSE2 (aarch64 and others), its small squares then on the
# portable path (test_raster_squares compares the two paths' bytes). A compile by the plain
# compiler, without the sanitizers: the plain build's to run.
if(NOT KYVADLO_SANITIZE)
  add_test(NAME raster-squares-without-sse2
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -O2 -mno-sse2 -c -o /dev/null
                   "-I$<JOIN:$<TARGET_PROPERTY:kyvadlo_render,INCLUDE_DIRECTORIES>,;-I>"
                   ${PROJECT_SOURCE_DIR}/src/render/raster_squares.cpp
           COMMAND_EXPAND_LISTS)
endif()

# The documentation: links and images resolve, the README's commands are CI's, and docs/cli.md
# is what scripts/cli_docs.py writes from the CLI's own help (regenerate it after changing an option).
kyvadlo_script_test(docs docs/test_docs.sh COST 6)
add_test(NAME docs-cli
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/cli_docs.py $<TARGET_FILE:kyvadlo> --markdown docs/cli.md --check
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# docs/scene-keys.md is what scripts/scene-keys-doc.sh writes from the parser's declarations.
add_test(NAME docs-scene-keys
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/scene-keys-doc.sh --check $<TARGET_FILE:kyvadlo>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

kyvadlo_script_test(hostile cli/test_hostile.sh COST 9)
# A scene's style path confined like its data files (test_hostile_styles.sh); no control byte
# of hostile input in any output (test_hostile_escapes.sh).
foreach(name styles escapes)
  kyvadlo_script_test(hostile-${name} cli/test_hostile_${name}.sh)
endforeach()

# The hard cases' table: every estimate at least two thirds of its true error (or the error
# below 1e-12 rad), against the stored and long-double references.
add_test(NAME bench-hard-cases COMMAND $<TARGET_FILE:kyvadlo> bench hard-cases --check
         --data ${CMAKE_CURRENT_SOURCE_DIR}/sim/data)
set_tests_properties(bench-hard-cases PROPERTIES COST 13)
