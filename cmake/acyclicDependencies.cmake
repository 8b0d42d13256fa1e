# Finds every dependency through its own CMake config (or pkg-config where a package ships
# no config) and exposes each as an imported target, so src/ links targets only.
# The same logic runs from the installed acyclicConfig.cmake (ACYCLIC_FIND_DEPENDENCY is
# find_dependency there, find_package here).
if(NOT COMMAND acyclic_find)
  macro(acyclic_find)
    find_package(${ARGV} REQUIRED)
  endmacro()
endif()

acyclic_find(Eigen3 3.3 NO_MODULE)
acyclic_find(ccd)
acyclic_find(octomap)
acyclic_find(fcl)
acyclic_find(urdfdom)
acyclic_find(assimp)
acyclic_find(Qhull)
acyclic_find(yaml-cpp)
acyclic_find(nlohmann_json 3)
acyclic_find(ompl)
acyclic_find(Threads)
find_package(PkgConfig REQUIRED)
pkg_check_modules(ACYCLIC_CLP REQUIRED IMPORTED_TARGET GLOBAL clp)

# OMPL 1.5 and urdfdom 3.0 export variables, not targets: wrap them.
if(NOT TARGET acyclic_dep::ompl)
  add_library(acyclic_dep::ompl INTERFACE IMPORTED GLOBAL)
  set_target_properties(acyclic_dep::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()
if(NOT TARGET acyclic_dep::urdfdom)
  add_library(acyclic_dep::urdfdom INTERFACE IMPORTED GLOBAL)
  set_target_properties(acyclic_dep::urdfdom PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${urdfdom_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${urdfdom_LIBRARIES}")
endif()
if(NOT TARGET acyclic_dep::octomap)
  add_library(acyclic_dep::octomap INTERFACE IMPORTED GLOBAL)
  set_target_properties(acyclic_dep::octomap PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OCTOMAP_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OCTOMAP_LIBRARIES}")
endif()
