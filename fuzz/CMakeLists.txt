# libFuzzer targets (ACYCLIC_FUZZ=ON, clang only): the problem parser, the robot description
# parser, the URDF reader, the plan reader, the YAML reader and the XML (SRDF) scanner. Each
# target gets a seed corpus built here at configure time from data/ and tests/data/ and a ctest
# `fuzz_<name>` (label `fuzz`) that runs it for ACYCLIC_FUZZ_SECONDS; a crash, a leak, an
# unexpected exception, a timeout (> 5 s for one input) or an out-of-memory (ACYCLIC_FUZZ_LIMITS
# below) fails the test and leaves the input in <build>/fuzz/artifacts/.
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
file(GLOB xml_seeds ${PROJECT_SOURCE_DIR}/data/*/*.srdf ${PROJECT_SOURCE_DIR}/data/*/*/*.srdf
     ${PROJECT_SOURCE_DIR}/tests/data/bad/*.srdf ${CMAKE_CURRENT_SOURCE_DIR}/seeds/xml/*)
acyclic_fuzz_seeds(problem ${problem_seeds})
acyclic_fuzz_seeds(robot ${robot_seeds})
acyclic_fuzz_seeds(urdf ${urdf_seeds})
acyclic_fuzz_seeds(plan ${plan_seeds})
file(GLOB yaml_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/yaml/*.yaml)
acyclic_fuzz_seeds(yaml ${problem_seeds} ${robot_seeds} ${yaml_seeds})
acyclic_fuzz_seeds(xml ${xml_seeds} ${urdf_seeds})

# Generated seeds for the size classes of issue 20: a deep kinematic chain (the URDF builder
# walks the tree without recursion), deeply nested XML and YAML, many YAML keys.
set(chain "<robot name='chain'>\n")
foreach(i RANGE 1 400)
  math(EXPR p "${i} - 1")
  string(APPEND chain "<link name='l${i}'/><joint name='j${i}' type='revolute'><parent link='l${p}'/>"
         "<child link='l${i}'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>\n")
endforeach()
file(WRITE "${seed_root}/urdf/generated_chain_400.urdf" "${chain}<link name='l0'/></robot>\n")
string(REPEAT "<a>" 2000 open_tags)
file(WRITE "${seed_root}/xml/generated_nested_2000.xml" "<robot>${open_tags}</robot>\n")
string(REPEAT "[" 500 open_lists)
file(WRITE "${seed_root}/yaml/generated_nested_500.yaml" "a: ${open_lists}\n")
set(keys "")
foreach(i RANGE 1 2000)
  string(APPEND keys "k${i}: ${i}\n")
endforeach()
file(WRITE "${seed_root}/yaml/generated_keys_2000.yaml" "${keys}k7: again\n")

# Limits per input (issue 20): a timeout and a memory budget, so that the hang and memory
# classes of bad input are caught by fuzzing: -timeout (s for one input), -rss_limit_mb (the
# whole process, ASan included), -malloc_limit_mb (one allocation: a count read from the input
# and allocated at once).
set(ACYCLIC_FUZZ_LIMITS -timeout=5 -rss_limit_mb=1024 -malloc_limit_mb=256)

# `acyclic_fuzz_targets` builds every target (scripts/run-tests.sh builds only that).
add_custom_target(acyclic_fuzz_targets)
foreach(name problem robot urdf plan yaml xml)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  add_dependencies(acyclic_fuzz_targets fuzz_${name})
  target_compile_definitions(fuzz_${name} PRIVATE ACYCLIC_FUZZ_BASE_DIR="${base_dir}"
                             ACYCLIC_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  target_link_libraries(fuzz_${name} PRIVATE acyclic)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)  # core/yaml_reader.hpp, core/xml_scan.hpp
  target_compile_options(fuzz_${name} PRIVATE ${ACYCLIC_FUZZ_COMPILE_OPTIONS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  acyclic_executable_defaults(fuzz_${name})
  set(corpus "${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}")
  set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}")
  file(MAKE_DIRECTORY "${corpus}" "${artifacts}")
  # New inputs go to corpus/<name> (kept between runs), the seeds are read from seeds/<name>.
  add_test(NAME fuzz_${name}
           COMMAND fuzz_${name} -max_total_time=${ACYCLIC_FUZZ_SECONDS} ${ACYCLIC_FUZZ_LIMITS}
                   -print_final_stats=1 -artifact_prefix=${artifacts}/ ${corpus} ${seed_root}/${name})
  math(EXPR timeout "${ACYCLIC_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endforeach()
