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
