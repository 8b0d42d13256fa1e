cmake_minimum_required(VERSION 3.25)
project(acyclic VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Acyclic multi-contact planner for legged robots (Tonneau et al., T-RO 2018)")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ACYCLIC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ACYCLIC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ACYCLIC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ACYCLIC_FUZZ "Build the libFuzzer targets of fuzz/ (clang; implies ACYCLIC_SANITIZE)" OFF)
option(ACYCLIC_WARNINGS_AS_ERRORS
       "Compile acyclic's own code (libraries, CLI, tests, benchmarks, fuzzers, Python module) with -Werror; scripts/run-tests.sh turns it on for gcc and clang"
       OFF)
option(ACYCLIC_PYTHON "Build the Python module acyclic (pybind11, numpy; python/, docs/python.md)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(ACYCLIC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ACYCLIC_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(ACYCLIC_SANITIZE ON)
  # Coverage instrumentation for libFuzzer in every library (src/CMakeLists.txt) and fuzz/
  # program; only the fuzz/ programs link the fuzzer's main. The CLI and the tests are not
  # instrumented (with ACYCLIC_BUILD_TESTS they run under ASan + UBSan only; scripts/run-tests.sh
  # runs the unit suite and the fuzz targets in one such build, see docs/reliability.md).
  set(ACYCLIC_FUZZ_COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()
if(ACYCLIC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # LeakSanitizer suppressions of third-party leaks, linked into every executable (acyclic_executable_defaults).
  add_library(acyclic_sanitizer_defaults OBJECT cmake/sanitizer_defaults.cpp)
  # gcc's shared ASan runtime finds the hook only in the dynamic symbol table.
  target_link_options(acyclic_sanitizer_defaults INTERFACE -Wl,--export-dynamic-symbol=__lsan_default_suppressions
                      -Wl,--export-dynamic-symbol=__lsan_default_options)
endif()
# The warnings of acyclic's own code (its libraries, src/CMakeLists.txt; every executable through
# acyclic_executable_defaults; the Python module), errors with ACYCLIC_WARNINGS_AS_ERRORS.
# Third-party headers are system includes, so only acyclic's code is checked.
set(ACYCLIC_WARNING_OPTIONS -Wall -Wextra -Wshadow -Wunused-parameter)
if(ACYCLIC_WARNINGS_AS_ERRORS)
  list(APPEND ACYCLIC_WARNING_OPTIONS -Werror)
endif()
function(acyclic_warnings target)
  target_compile_options(${target} PRIVATE ${ACYCLIC_WARNING_OPTIONS})
endfunction()
# Executables (CLI, tests, benchmarks, fuzzers) call this.
function(acyclic_executable_defaults target)
  acyclic_warnings(${target})
  if(TARGET acyclic_sanitizer_defaults)
    target_link_libraries(${target} PRIVATE acyclic_sanitizer_defaults)
  endif()
endfunction()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(acyclicDependencies)

add_subdirectory(src)
add_subdirectory(apps/acyclic)

if(ACYCLIC_BUILD_TESTS OR ACYCLIC_BUILD_BENCHMARKS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(ACYCLIC_FUZZ)
  enable_testing()
  add_subdirectory(fuzz)
endif()

if(ACYCLIC_PYTHON)
  if(ACYCLIC_SANITIZE)
    message(FATAL_ERROR "ACYCLIC_PYTHON with ACYCLIC_SANITIZE: a sanitized module cannot be loaded by python")
  endif()
  enable_testing()
  add_subdirectory(python)
endif()

include(acyclicInstall)
