include(GNUInstallDirs)
# Installs acyclic into a scratch prefix, then configures and builds the consumer project
# in consumer/ against it with find_package(acyclic), and runs it.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/install)
add_test(NAME packaging_install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${prefix})
add_test(NAME packaging_consumer
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    --test-command consumer)
set_tests_properties(packaging_install PROPERTIES FIXTURES_SETUP acyclic_installed LABELS "unit;packaging")
set_tests_properties(packaging_consumer PROPERTIES FIXTURES_REQUIRED acyclic_installed LABELS "unit;packaging"
  TIMEOUT 600)
# examples/plan_problem, the README's library example, against the same install: plans the
# installed hrp2_stairs problem and writes its plan.
add_test(NAME packaging_example
  COMMAND ${CMAKE_CTEST_COMMAND}
    --build-and-test ${PROJECT_SOURCE_DIR}/examples/plan_problem ${CMAKE_CURRENT_BINARY_DIR}/example
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
    --test-command plan_problem ${prefix}/${CMAKE_INSTALL_DATADIR}/acyclic/problems/hrp2_stairs.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/example/stairs.plan.json)
set_tests_properties(packaging_example PROPERTIES FIXTURES_REQUIRED acyclic_installed LABELS "unit;packaging"
  TIMEOUT 600 PASS_REGULAR_EXPRESSION "hrp2_stairs: solved")
