# One static library per module (src/<module>/*.cpp), linked only to the modules it may use:
# the layering of DESIGN.md (core <- robot <- scene <- equilibrium <- reachability <- guide
# <- contact <- motion <- planner <- io) is enforced by the linker, not only by convention.
# `acyclic` (exported as acyclic::acyclic) is the interface target users link: all modules.
add_library(acyclic INTERFACE)
add_library(acyclic::acyclic ALIAS acyclic)
set(ACYCLIC_MODULE_TARGETS "" CACHE INTERNAL "")

function(acyclic_module name)
  cmake_parse_arguments(M "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  # A module below that has no sources yet (work in progress) is skipped, not linked by name.
  foreach(kind PUBLIC PRIVATE)
    set(kept "")
    foreach(dep ${M_${kind}})
      if(dep MATCHES "^acyclic_" AND NOT TARGET ${dep})
        message(STATUS "acyclic: module ${name}: ${dep} has no sources yet, not linked")
      else()
        list(APPEND kept ${dep})
      endif()
    endforeach()
    set(M_${kind} ${kept})
  endforeach()
  set(t acyclic_${name})
  add_library(${t} STATIC ${sources})
  add_library(acyclic::${name} ALIAS ${t})
  target_include_directories(${t}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_features(${t} PUBLIC cxx_std_17)
  target_compile_options(${t} PRIVATE ${ACYCLIC_FUZZ_COMPILE_OPTIONS})
  acyclic_warnings(${t})
  target_compile_definitions(${t} PRIVATE ACYCLIC_VERSION="${PROJECT_VERSION}")
  target_link_libraries(${t} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  target_link_libraries(acyclic INTERFACE ${t})
  set(ACYCLIC_MODULE_TARGETS ${ACYCLIC_MODULE_TARGETS} ${t} CACHE INTERNAL "")
endfunction()

acyclic_module(core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE assimp::assimp yaml-cpp)
acyclic_module(robot PUBLIC acyclic_core fcl PRIVATE acyclic_dep::urdfdom yaml-cpp)
acyclic_module(scene PUBLIC acyclic_robot fcl PRIVATE yaml-cpp)
acyclic_module(equilibrium PUBLIC acyclic_core PRIVATE PkgConfig::ACYCLIC_CLP)
acyclic_module(reachability PUBLIC acyclic_scene PRIVATE Qhull::qhull_r Qhull::qhullcpp yaml-cpp)
acyclic_module(guide PUBLIC acyclic_reachability PRIVATE acyclic_dep::ompl)
acyclic_module(contact PUBLIC acyclic_guide acyclic_equilibrium acyclic_dep::octomap PRIVATE yaml-cpp)
acyclic_module(motion PUBLIC acyclic_contact PRIVATE acyclic_dep::ompl)
acyclic_module(planner PUBLIC acyclic_motion acyclic_contact acyclic_guide acyclic_equilibrium)
acyclic_module(io PUBLIC acyclic_planner PRIVATE yaml-cpp nlohmann_json::nlohmann_json)

# Unity builds (-DCMAKE_UNITY_BUILD=ON, as scripts/run-tests.sh builds) compile up to 8 sources of
# a module as one translation unit: names of a file's anonymous namespace must not repeat
# another file's of the same module (a clash shows as a redefinition in Unity/unity_*.cxx).
