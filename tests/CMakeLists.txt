find_package(doctest REQUIRED)

add_executable(kyvadlo_sim_tests
  main.cpp
  sim/test_units.cpp
  sim/test_linear.cpp
  sim/test_simple_exact.cpp
  sim/test_period.cpp
  sim/test_integrate.cpp
  sim/test_long_runs.cpp
  sim/test_double.cpp
  sim/test_stability.cpp)
target_link_libraries(kyvadlo_sim_tests PRIVATE kyvadlo_sim doctest::doctest kyvadlo_options)

include(doctest)
doctest_discover_tests(kyvadlo_sim_tests)

add_executable(kyvadlo_render_tests
  main.cpp
  render/test_contour.cpp
  render/test_surface.cpp
  render/test_ticks.cpp
  scene/test_scene_parse.cpp)
target_link_libraries(kyvadlo_render_tests PRIVATE kyvadlo_scene doctest::doctest kyvadlo_options)
target_compile_definitions(kyvadlo_render_tests PRIVATE KYVADLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
doctest_discover_tests(kyvadlo_render_tests)

# The command line, end to end: exit codes, formats, messages.
add_test(NAME cli COMMAND ${CMAKE_COMMAND} -E env KYVADLO=$<TARGET_FILE:kyvadlo>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
