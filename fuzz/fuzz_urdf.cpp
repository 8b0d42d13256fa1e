// libFuzzer target: the URDF reader (robot RobotModel::fromUrdfString) and the collision model
// built from it, on arbitrary XML text (kinematic tree checks: joint loops, missing parents,
// limits, geometry).
#include "acyclic/robot/robot_collision.hpp"
#include "acyclic/robot/robot_model.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  acyclic::fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acyclic::fuzz::text(data, size);
  acyclic::fuzz::expectOnlyInputErrors([&]() {
    acyclic::UrdfOptions options;
    options.floatingBase = size % 2 == 0;
    const acyclic::RobotModel model =
        acyclic::RobotModel::fromUrdfString(text, ACYCLIC_FUZZ_BASE_DIR "/fuzz_input.urdf", options);
    acyclic::RobotCollisionModel::build(model);
  });
  return 0;
}
