// libFuzzer target: the problem parser (io loadProblemFromString) on arbitrary YAML text. The
// input stands for a file in tests/data/bad/, so the corpus's relative robot, scene and mesh
// paths resolve (the seeds of data/problems/ are rewritten accordingly by fuzz/CMakeLists.txt).
// A loaded problem's key configurations along the straight start-goal guide are made too.
#include "acyclic/guide/guide_planner.hpp"
#include "acyclic/guide/root_path.hpp"
#include "acyclic/io/problem_io.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  acyclic::fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acyclic::fuzz::text(data, size);
  acyclic::fuzz::expectOnlyInputErrors([&]() {
    const acyclic::Problem p = acyclic::loadProblemFromString(text, ACYCLIC_FUZZ_BASE_DIR "/fuzz_input.yaml");
    // The first loop whose trip count the parameters drive (key configurations every step
    // along the guide), on the straight start-goal guide: bounded by the load-time checks.
    acyclic::RootPath straight;
    straight.waypoints = {p.start, p.goal};
    straight.discretize(p.guideParameters().step);
  });
  return 0;
}
