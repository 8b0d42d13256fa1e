# libFuzzer targets (ACYCLIC_FUZZ=ON, clang only): the problem parser, the robot description
# parser, the URDF reader and the plan reader. Each target gets a seed corpus built here at
# configure time from data/ and tests/data/ and a ctest `fuzz_<name>` (label `fuzz`) that runs it
# for ACYCLIC_FUZZ_SECONDS; a crash, a leak, an unexpected exception, a timeout (> 10 s for one
# input) or an out-of-memory fails the test and leaves the input in <build>/fuzz/artifacts/.
# See docs/reliability.md.
set(ACYCLIC_FUZZ_SECONDS 60 CACHE STRING "Run time of each fuzz target under ctest, in seconds")

set(base_dir "${PROJECT_SOURCE_DIR}/tests/data/bad")
set(seed_root "${CMAKE_CURRENT_BINARY_DIR}/seeds")
file(REMOVE_RECURSE "${seed_root}")

# acyclic_fuzz_seeds(TARGET FILES...): copies the files into the target's seed folder. The
# inputs stand for files in tests/data/bad/, so paths relative to data/problems/ and
# data/robots/<robot>/ are rewritten to resolve from there.
function(acyclic_fuzz_seeds target)
  foreach(f ${ARGN})
    file(READ "${f}" text)
    get_filename_component(dir "${f}" DIRECTORY)
    file(RELATIVE_PATH rel "${base_dir}" "${dir}")
    if(dir MATCHES "/data/problems$")
      string(REPLACE "../robots/" "${rel}/../robots/" text "${text}")
      string(REPLACE "../scenes/" "${rel}/../scenes/" text "${text}")
    elseif(dir MATCHES "/data/robots/[^/]+$")
      string(REGEX REPLACE "(urdf|srdf): ([^\n]+)" "\\1: ${rel}/\\2" text "${text}")
    endif()
    get_filename_component(name "${f}" NAME)
    file(RELATIVE_PATH id "${PROJECT_SOURCE_DIR}" "${dir}")
    string(REPLACE "/" "_" id "${id}")
    file(WRITE "${seed_root}/${target}/${id}_${name}" "${text}")
  endforeach()
endfunction()

file(GLOB problem_seeds ${PROJECT_SOURCE_DIR}/data/problems/*.yaml ${PROJECT_SOURCE_DIR}/tests/data/planner/*.yaml
     ${PROJECT_SOURCE_DIR}/tests/data/bad/*.yaml ${CMAKE_CURRENT_SOURCE_DIR}/seeds/problem/*.yaml)
file(GLOB robot_seeds ${PROJECT_SOURCE_DIR}/data/robots/*/*.yaml ${PROJECT_SOURCE_DIR}/tests/data/bad/robot_*.yaml)
file(GLOB_RECURSE urdf_seeds ${PROJECT_SOURCE_DIR}/data/*.urdf ${PROJECT_SOURCE_DIR}/tests/data/*.urdf)
file(GLOB plan_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/plan/*.json ${PROJECT_SOURCE_DIR}/tests/data/bad/*.json)
acyclic_fuzz_seeds(problem ${problem_seeds})
acyclic_fuzz_seeds(robot ${robot_seeds})
acyclic_fuzz_seeds(urdf ${urdf_seeds})
acyclic_fuzz_seeds(plan ${plan_seeds})

foreach(name problem robot urdf plan)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE ACYCLIC_FUZZ_BASE_DIR="${base_dir}"
                             ACYCLIC_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  target_link_libraries(fuzz_${name} PRIVATE acyclic)
  target_compile_options(fuzz_${name} PRIVATE ${ACYCLIC_FUZZ_COMPILE_OPTIONS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  acyclic_executable_defaults(fuzz_${name})
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}")
  set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}")
  file(MAKE_DIRECTORY "${corpus}" "${artifacts}")
  # New inputs go to corpus/<name> (kept between runs), the seeds are read from seeds/<name>.
  add_test(NAME fuzz_${name}
           COMMAND fuzz_${name} -max_total_time=${ACYCLIC_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${artifacts}/ ${corpus} ${seed_root}/${name})
  math(EXPR timeout "${ACYCLIC_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endforeach()
