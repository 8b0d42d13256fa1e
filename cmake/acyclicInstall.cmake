include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS acyclic ${ACYCLIC_MODULE_TARGETS} EXPORT acyclicTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS acyclic_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/acyclic DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/acyclic)

set(ACYCLIC_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/acyclic)
install(EXPORT acyclicTargets NAMESPACE acyclic:: DESTINATION ${ACYCLIC_CMAKE_DIR})
configure_package_config_file(cmake/acyclicConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/acyclicConfig.cmake INSTALL_DESTINATION ${ACYCLIC_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/acyclicConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/acyclicConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/acyclicConfigVersion.cmake
              cmake/acyclicDependencies.cmake
        DESTINATION ${ACYCLIC_CMAKE_DIR})
