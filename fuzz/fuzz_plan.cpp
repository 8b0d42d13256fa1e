// libFuzzer target: the plan reader (io readPlanFromString) on arbitrary JSON text, against the
// HRP-2 model (loaded once), the robot of the default problem.
#include <memory>

#include "acyclic/io/plan_io.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "fuzz_common.hpp"

namespace {
std::unique_ptr<acyclic::RobotDescription> robot;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  acyclic::fuzz::quiet();
  robot = std::make_unique<acyclic::RobotDescription>(
      acyclic::loadRobotDescription(ACYCLIC_FUZZ_DATA_DIR "/robots/hrp2/hrp2.yaml"));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acyclic::fuzz::text(data, size);
  acyclic::fuzz::expectOnlyInputErrors(
      [&]() { acyclic::readPlanFromString(text, "fuzz_input.plan.json", robot->model); });
  return 0;
}
