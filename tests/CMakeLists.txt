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

# The command line, end to end: exit codes, formats, messages.
add_test(NAME cli COMMAND ${CMAKE_COMMAND} -E env KYVADLO=$<TARGET_FILE:kyvadlo>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh)
