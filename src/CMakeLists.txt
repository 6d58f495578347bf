# core: shared vocabulary (errors, units). No third-party headers but fmt.
add_library(kyvadlo_core STATIC
  core/error.cpp
  core/units.cpp
  core/atomic_file.cpp)
target_include_directories(kyvadlo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(kyvadlo_core PUBLIC fmt::fmt PRIVATE kyvadlo_options)

# sim: the simulation stage. Boost (odeint, math) and fmt; nothing graphical.
add_library(kyvadlo_sim STATIC
  sim/params.cpp
  sim/models.cpp
  sim/elliptic.cpp
  sim/exact_linear.cpp
  sim/exact_simple.cpp
  sim/period.cpp
  sim/integrate.cpp
  sim/simulate.cpp
  sim/crossings.cpp
  sim/normal_modes.cpp
  sim/stability.cpp)
target_link_libraries(kyvadlo_sim PUBLIC kyvadlo_core Boost::headers PRIVATE kyvadlo_options)

# The thin command-line executable.
add_executable(kyvadlo
  cli/main.cpp
  cli/cli_values.cpp
  cli/cmd_period.cpp
  cli/cmd_simulate.cpp
  cli/cmd_stability.cpp
  cli/cmd_bench.cpp)
target_link_libraries(kyvadlo PRIVATE kyvadlo_sim CLI11::CLI11 kyvadlo_options)
