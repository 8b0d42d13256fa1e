// libFuzzer target: the robot description parser (robot loadRobotDescriptionFromString) on
// arbitrary YAML text standing for a file in tests/data/bad/ (relative URDF/SRDF paths of the
// seeds resolve from there).
#include "acyclic/robot/robot_description.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  acyclic::fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acyclic::fuzz::text(data, size);
  acyclic::fuzz::expectOnlyInputErrors(
      [&]() { acyclic::loadRobotDescriptionFromString(text, ACYCLIC_FUZZ_BASE_DIR "/fuzz_input.yaml"); });
  return 0;
}
