# One library; every module's sources are picked up from src/<module>/*.cpp.
file(GLOB_RECURSE ACYCLIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(acyclic ${ACYCLIC_SOURCES})
add_library(acyclic::acyclic ALIAS acyclic)
target_include_directories(acyclic
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_features(acyclic PUBLIC cxx_std_17)
target_compile_options(acyclic PRIVATE -Wall -Wextra -Wno-unused-parameter)
target_compile_definitions(acyclic PRIVATE ACYCLIC_VERSION="${PROJECT_VERSION}")
target_link_libraries(acyclic
  PUBLIC Eigen3::Eigen fcl acyclic_dep::octomap
  PRIVATE acyclic_dep::urdfdom assimp::assimp Qhull::qhull_r Qhull::qhullcpp yaml-cpp
          nlohmann_json::nlohmann_json acyclic_dep::ompl PkgConfig::ACYCLIC_CLP Threads::Threads)
set_target_properties(acyclic PROPERTIES POSITION_INDEPENDENT_CODE ON)
