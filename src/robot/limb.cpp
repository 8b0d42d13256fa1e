#include "acyclic/robot/limb.hpp"

#include <algorithm>

#include "acyclic/core/error.hpp"

namespace acyclic {

const char* contactTypeName(ContactType type) { return type == ContactType::Surface ? "surface" : "point"; }

Limb makeLimb(const RobotModel& model, const std::string& name, const std::string& rootJoint,
              const std::string& effectorFrame) {
  Limb limb;
  limb.name = name;
  limb.rootJoint = model.jointId(rootJoint);
  if (limb.rootJoint == 0)
    throw InputError("", "", "limb '" + name + "': the root joint must be a moving joint, not the robot's root");
  limb.effectorFrame = model.frameId(effectorFrame);
  int j = model.frame(limb.effectorFrame).joint;
  limb.effectorBody = j;
  while (j > 0 && j != limb.rootJoint) {
    limb.joints.push_back(j);
    j = model.joint(j).parent;
  }
  if (j != limb.rootJoint)
    throw InputError("", "",
                     "limb '" + name + "': frame '" + effectorFrame + "' is not below joint '" + rootJoint + "'");
  limb.joints.push_back(limb.rootJoint);
  std::reverse(limb.joints.begin(), limb.joints.end());
  for (int id : limb.joints) {
    limb.qIndices.push_back(model.joint(id).idxQ);
    limb.vIndices.push_back(model.joint(id).idxV);
  }
  return limb;
}

}  // namespace acyclic
