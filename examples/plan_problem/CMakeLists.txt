# A user program planning a problem file with the installed acyclic package:
#   cmake -S examples/plan_problem -B build-example -DCMAKE_PREFIX_PATH=<the install prefix of acyclic>
#   cmake --build build-example && build-example/plan_problem PROBLEM.yaml [PLAN.json]
# The test suite builds and runs it against a scratch install (ctest packaging_example).
cmake_minimum_required(VERSION 3.25)
project(acyclic_example_plan_problem LANGUAGES CXX)
find_package(acyclic REQUIRED)
add_executable(plan_problem main.cpp)
target_link_libraries(plan_problem PRIVATE acyclic::acyclic)
