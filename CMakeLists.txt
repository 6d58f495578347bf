cmake_minimum_required(VERSION 3.25)
project(kyvadlo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(KYVADLO_WERROR "Treat compiler warnings as errors" OFF)
option(KYVADLO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KYVADLO_BUILD_TESTS "Build the doctest suite" ON)
option(KYVADLO_FUZZ "Build the libFuzzer targets (clang); everything with ASan and UBSan" OFF)

find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings live in one INTERFACE target that every kyvadlo target links.
add_library(kyvadlo_warnings INTERFACE)
target_compile_options(kyvadlo_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wimplicit-fallthrough
  $<$<BOOL:${KYVADLO_WERROR}>:-Werror>
  # GCC 12 reports std::variant's destructor of a layer holding a std::string as freeing a
  # non-heap pointer (a known false positive of its -O3 inliner).
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-free-nonheap-object>
  # Clang also counts double -> long double, which the elliptic functions do on purpose.
  $<$<CXX_COMPILER_ID:Clang>:-Wno-double-promotion>)

add_library(kyvadlo_options INTERFACE)
target_link_libraries(kyvadlo_options INTERFACE kyvadlo_warnings)
if(KYVADLO_SANITIZE)
  target_compile_options(kyvadlo_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(kyvadlo_options INTERFACE -fsanitize=address,undefined)
endif()

if(KYVADLO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KYVADLO_FUZZ needs clang (libFuzzer): configure with the 'fuzz' preset")
  endif()
  target_compile_options(kyvadlo_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(kyvadlo_options INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(src)

if(KYVADLO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(KYVADLO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installing: the executables, the data they find beside themselves (PREFIX/share/kyvadlo:
# styles, the ready galleries, the pinned fonts' configuration), the man page and the bash
# completion generated from the CLI's own --help, and the CMake package for figure tests.
if(NOT KYVADLO_FUZZ)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(KYVADLO_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/kyvadlo)
  install(TARGETS kyvadlo kyvadlo-figure kyvadlo-full RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY styles DESTINATION ${KYVADLO_DATA_INSTALL_DIR} FILES_MATCHING PATTERN "*.toml")
  foreach(gallery thesis teaching examples chaos)
    install(DIRECTORY scenes/${gallery} DESTINATION ${KYVADLO_DATA_INSTALL_DIR}/scenes FILES_MATCHING PATTERN "*.toml" PATTERN "*.csv")
  endforeach()
  # The test fonts' file with a per-user cache (the build tree's keeps its cache in the build).
  set(KYVADLO_FONT_CACHE "~/.cache/kyvadlo-fontconfig")
  configure_file(tests/fonts/fonts.conf.in ${CMAKE_BINARY_DIR}/install/fonts.conf @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/install/fonts.conf DESTINATION ${KYVADLO_DATA_INSTALL_DIR})
  # The cluster recipes (docs/cluster.md), run from where they are installed.
  install(PROGRAMS recipes/parallel.sh recipes/slurm.sbatch recipes/slurm-submit.sh recipes/slurm-one-node.sh
          DESTINATION ${KYVADLO_DATA_INSTALL_DIR}/recipes)

  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(man_page ${CMAKE_BINARY_DIR}/install/kyvadlo.1)
  set(completion ${CMAKE_BINARY_DIR}/install/kyvadlo.bash)
  add_custom_command(OUTPUT ${man_page} ${completion}
                     COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
                             ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/cli_docs.py
                             $<TARGET_FILE:kyvadlo> ${PROJECT_VERSION} ${man_page} ${completion}
                     DEPENDS kyvadlo kyvadlo-figure kyvadlo-full ${PROJECT_SOURCE_DIR}/scripts/cli_docs.py
                     COMMENT "kyvadlo(1) and the bash completion from kyvadlo --help")
  add_custom_target(kyvadlo_cli_docs ALL DEPENDS ${man_page} ${completion})
  install(FILES ${man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME kyvadlo)

  configure_package_config_file(cmake/kyvadloConfig.cmake.in ${CMAKE_BINARY_DIR}/install/kyvadloConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kyvadlo
                                PATH_VARS CMAKE_INSTALL_BINDIR KYVADLO_DATA_INSTALL_DIR)
  write_basic_package_version_file(${CMAKE_BINARY_DIR}/install/kyvadloConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_BINARY_DIR}/install/kyvadloConfig.cmake ${CMAKE_BINARY_DIR}/install/kyvadloConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/kyvadlo)

  # cpack -G DEB: the shared libraries' packages found by dpkg-shlibdeps, plus the fonts the
  # styles name, which no library links to.
  set(CPACK_PACKAGE_NAME kyvadlo)
  set(CPACK_PACKAGE_VENDOR kyvadlo)
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Offline renderer of pendulum dynamics: exact periods, trajectories, figures and videos")
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_MAINTAINER "kyvadlo maintainers <kyvadlo@localhost>")
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_STRIP_FILES ON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-cmu, fonts-dejavu-core")
  include(CPack)
endif()
