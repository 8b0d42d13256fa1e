# Python bindings (-DACYCLIC_PYTHON=ON): module `acyclic` (pybind11 + numpy, Debian python3-pybind11,
# pybind11-dev, python3-numpy; tests: python3-pytest). Built as build/python/acyclic*.so
# (PYTHONPATH=build/python), installed to ACYCLIC_PYTHON_INSTALL_DIR. docs/python.md.
#
# The interpreter: Python3_EXECUTABLE when given, otherwise the system's /usr/bin/python3 when it
# exists (Debian's pybind11 and numpy are installed for it; a python3 of pyenv or a virtualenv earlier
# on PATH usually lacks them), otherwise FindPython3's choice.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the acyclic module")
endif()
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(acyclic_python MODULE acyclic_module.cpp)
set_target_properties(acyclic_python PROPERTIES OUTPUT_NAME acyclic LIBRARY_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/python)
target_link_libraries(acyclic_python PRIVATE acyclic)
target_compile_definitions(acyclic_python PRIVATE ACYCLIC_VERSION="${PROJECT_VERSION}")
acyclic_warnings(acyclic_python)

# Debian's python searches PREFIX/lib/python3.X/dist-packages (e.g. /usr/local/...), others site-packages.
set(_acyclic_site site-packages)
if(EXISTS /etc/debian_version)
  set(_acyclic_site dist-packages)
endif()
set(ACYCLIC_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${_acyclic_site}"
    CACHE STRING "Where the acyclic Python module is installed (relative to the install prefix, or absolute)")
install(TARGETS acyclic_python LIBRARY DESTINATION ${ACYCLIC_PYTHON_INSTALL_DIR})

if(ACYCLIC_BUILD_TESTS)
  # pytest (python/tests, and the worked example of docs/python.md), labelled `python`: the
  # sanitizer build excludes it (an ASan library cannot be loaded into an uninstrumented python).
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES LABELS "unit;python" TIMEOUT 900 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ACYCLIC_SOURCE_DIR=${PROJECT_SOURCE_DIR};ACYCLIC_CLI=$<TARGET_FILE:acyclic_cli>;PYTHONDONTWRITEBYTECODE=1")
endif()

if(ACYCLIC_BUILD_BENCHMARKS)
  # A short run of the Python benchmarks (overhead of acyclic.plan, thread scaling); the figures
  # of docs/python.md come from the defaults.
  add_test(NAME bench_python
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py --runs 3 --jobs 4)
  set_tests_properties(bench_python PROPERTIES LABELS "bench;python" TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()
