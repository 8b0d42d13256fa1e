# Unit tests: one executable per module folder tests/<module>/test_*.cpp, labelled `unit`.
# Benchmarks: tests/bench/bench_*.cpp, each a Google Benchmark program, labelled `bench`.
set(ACYCLIC_TEST_DEFINES
  ACYCLIC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  ACYCLIC_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  ACYCLIC_CLI_PATH="$<TARGET_FILE:acyclic_cli>")

# Unity builds (-DCMAKE_UNITY_BUILD=ON, as scripts/run-tests.sh builds) compile up to 8 sources of
# a test program as one translation unit: helpers shared by several files live in a header
# (app/cli_runner.hpp, planner/report_dump.hpp, ...), and names of a file's anonymous namespace
# must not repeat another file's of its program (a clash shows as a redefinition in
# Unity/unity_*.cxx: rename the helper or share it).

if(ACYCLIC_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB ACYCLIC_TEST_MODULES LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
       ${CMAKE_CURRENT_SOURCE_DIR}/*)
  # gtest filters of the slow tests per module: 100 plans each (determinism), 20 seeds of two
  # scenarios (end to end, every plan verified).
  set(ACYCLIC_SLOW_TESTS_app "Determinism.HundredRuns*")
  set(ACYCLIC_SLOW_TESTS_io "Scenarios.*")
  foreach(module ${ACYCLIC_TEST_MODULES})
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module} OR module MATCHES "^(bench|data|packaging)$")
      continue()
    endif()
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/test_*.cpp)
    if(NOT sources)
      continue()
    endif()
    add_executable(test_${module} ${sources})
    target_include_directories(test_${module} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(test_${module} PRIVATE ${ACYCLIC_TEST_DEFINES})
    # A module's tests link that module only (and what it uses), so a module builds and
    # tests on its own while others are work in progress.
    set(lib acyclic_${module})
    if(NOT TARGET ${lib})
      set(lib acyclic)
    endif()
    target_link_libraries(test_${module} PRIVATE ${lib} GTest::gtest_main GTest::gmock
                          nlohmann_json::nlohmann_json yaml-cpp fcl)
    acyclic_executable_defaults(test_${module})
    # Test names are prefixed by the module (ctest -R "^robot\\." runs one module). Tests of
    # many whole plans are labelled `slow` instead of `unit` (ctest -LE slow for a quick pass).
    if(DEFINED ACYCLIC_SLOW_TESTS_${module})
      gtest_discover_tests(test_${module} TEST_PREFIX "${module}." TEST_FILTER "-${ACYCLIC_SLOW_TESTS_${module}}"
                           PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
      gtest_discover_tests(test_${module} TEST_PREFIX "${module}." TEST_FILTER "${ACYCLIC_SLOW_TESTS_${module}}"
                           PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
    else()
      gtest_discover_tests(test_${module} TEST_PREFIX "${module}." PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
    endif()
  endforeach()
  add_subdirectory(packaging)
endif()

if(ACYCLIC_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE ${ACYCLIC_TEST_DEFINES})
    string(REGEX REPLACE "^bench_" "" module ${name})
    set(lib acyclic_${module})
    if(NOT TARGET ${lib})
      set(lib acyclic)
    endif()
    target_link_libraries(${name} PRIVATE ${lib} benchmark::benchmark nlohmann_json::nlohmann_json fcl)
    acyclic_executable_defaults(${name})
    # Short runs under ctest (a smoke run that still reports medians); run the binary
    # directly with its defaults for the figures quoted in the README.
    add_test(NAME ${name} COMMAND ${name} --benchmark_min_time=0.05 --benchmark_repetitions=3
             --benchmark_report_aggregates_only=true)
    set_tests_properties(${name} PROPERTIES LABELS bench)
  endforeach()
endif()

find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
  set_tests_properties(format_check PROPERTIES LABELS "unit;format")
endif()

# The bound on function length: no function in src/ over 80 lines (scripts/function-lengths.py lists them).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME function_lengths COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/function-lengths.py
                                         --max 80 ${PROJECT_SOURCE_DIR}/src)
  set_tests_properties(function_lengths PROPERTIES LABELS "unit;format")
  # No shipped file names a path outside the repository (external data by package:// URIs).
  add_test(NAME shipped_paths COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check-paths.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(shipped_paths PROPERTIES LABELS "unit;format")
endif()

# Scenario benchmark through the CLI (short; `acyclic bench PROBLEM --runs 100` for the figures
# quoted in docs/planner.md).
if(ACYCLIC_BUILD_BENCHMARKS)
  add_test(NAME bench_plan_hrp2_stairs
           COMMAND $<TARGET_FILE:acyclic_cli> bench ${PROJECT_SOURCE_DIR}/data/problems/hrp2_stairs.yaml --runs 5 --verify)
  set_tests_properties(bench_plan_hrp2_stairs PROPERTIES LABELS bench TIMEOUT 300)
  # The resource policy's wall-clock figures (docs/reliability.md): how far past --time-limit 2
  # each plan ends, cold and warm (printed, not asserted: a shared machine's load is not the
  # planner's); bad inputs rejected with their exit code within their memory budget.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    add_test(NAME bench_resource_check
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/resource-check.py
                     --acyclic $<TARGET_FILE:acyclic_cli> --limit 2 --report-time)
    set_tests_properties(bench_resource_check PROPERTIES LABELS bench TIMEOUT 1800)
  endif()
  # Scene scaling (issue 16, docs/performance.md): HyQ over one terrain meshed at 10^3, 10^4
  # and 10^5 triangles, generated into the build folder by scripts/make-terrain.py. The 10^6
  # case and the 2x targets only with -DACYCLIC_LONG_BENCHMARKS=ON (label `long`).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND)
    set(terrain_scaling ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/terrain-scaling.py --acyclic
                        $<TARGET_FILE:acyclic_cli> --work-dir ${CMAKE_BINARY_DIR}/terrain)
    add_test(NAME bench_terrain_scaling COMMAND ${terrain_scaling} --sizes 1000,10000,100000 --runs 3)
    set_tests_properties(bench_terrain_scaling PROPERTIES LABELS bench TIMEOUT 1200)
    option(ACYCLIC_LONG_BENCHMARKS "add the long benchmarks (10^6-triangle terrain) to ctest -L bench" OFF)
    if(ACYCLIC_LONG_BENCHMARKS)
      add_test(NAME bench_terrain_scaling_long COMMAND ${terrain_scaling} --sizes 1000,1000000 --runs 10
                                                       --check-ratio 2 --check-rss 300 --check-load 3)
      set_tests_properties(bench_terrain_scaling_long PROPERTIES LABELS "bench;long" TIMEOUT 7200)
    endif()
  endif()
endif()
