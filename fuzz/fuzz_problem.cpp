// libFuzzer target: the problem parser (io loadProblemFromString) on arbitrary YAML text. The
// input stands for a file in tests/data/bad/, so the corpus's relative robot, scene and mesh
// paths resolve (the seeds of data/problems/ are rewritten accordingly by fuzz/CMakeLists.txt).
#include "acyclic/io/problem_io.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  acyclic::fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acyclic::fuzz::text(data, size);
  acyclic::fuzz::expectOnlyInputErrors(
      [&]() { acyclic::loadProblemFromString(text, ACYCLIC_FUZZ_BASE_DIR "/fuzz_input.yaml"); });
  return 0;
}
