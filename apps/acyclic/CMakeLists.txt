find_package(CLI11 REQUIRED)
file(GLOB ACYCLIC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(acyclic_cli ${ACYCLIC_CLI_SOURCES})
set_target_properties(acyclic_cli PROPERTIES OUTPUT_NAME acyclic RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(acyclic_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(acyclic_cli PRIVATE ACYCLIC_VERSION="${PROJECT_VERSION}"
  ACYCLIC_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  ACYCLIC_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/acyclic")
target_link_libraries(acyclic_cli PRIVATE acyclic CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)
acyclic_executable_defaults(acyclic_cli)
