#pragma once
/// @file
/// The robot description YAML (docs/robot-description.md): a URDF (+ optional SRDF) with the
/// planner's view of the robot — limbs (paper Sec. III), the trunk volume W0 (paper Sec. IV-A,
/// eq. 5, before scaling by s), the extra root joints planned with the root by P1 (r in the
/// paper) and named reference postures.
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/robot/limb.hpp"
#include "acyclic/robot/robot_collision.hpp"
#include "acyclic/robot/robot_model.hpp"

namespace acyclic {

/// A box of the trunk volume W0, in the root frame (placed at the default posture).
struct TrunkBox {
  Iso3 X_RB = Iso3::Identity();  ///< box centre and axes in the root (joint 0 body) frame, default posture
  int joint = 0;                 ///< body (joint id) the box moves with: it follows the extra root joints above it
  Vec3 size = Vec3::Zero();      ///< full size along the box axes
  std::string source;            ///< "link LINK" (AABB of the link's geometry) or "box FRAME"
};

struct ReferencePosture {
  std::string name;
  VecX q;  ///< full configuration (size nq); unlisted joints are 0
};

struct RobotDescription {
  std::string name;
  std::string file;                      ///< the YAML file
  std::string urdfPath;                  ///< resolved
  std::string srdfPath;                  ///< resolved, empty if none
  std::vector<std::string> packageDirs;  ///< resolved
  RobotModel model;
  RobotCollisionModel collision;
  std::vector<Limb> limbs;
  std::vector<int> extraRootJoints;  ///< joint ids
  std::vector<TrunkBox> trunkVolume;
  std::vector<ReferencePosture> postures;
  int defaultPosture = 0;  ///< index into postures

  /// @throws InputError naming the unknown limb / posture.
  const Limb& limb(const std::string& name) const;
  int limbIndex(const std::string& name) const;
  const ReferencePosture& posture(const std::string& name) const;
  const VecX& defaultConfiguration() const { return postures.at(defaultPosture).q; }
};

/// Loads a robot description YAML, its URDF/SRDF and meshes.
/// @throws InputError naming the YAML file, the dotted field and what was expected (unknown
/// key, unknown joint/frame in a limb, bad quaternion or out-of-limits value in a posture, ...).
RobotDescription loadRobotDescription(const std::string& path);
/// Parses robot description YAML text; `name` stands for the file in messages and relative
/// paths (URDF, SRDF, package folders, ROMs) are resolved against `name`'s folder.
RobotDescription loadRobotDescriptionFromString(const std::string& text, const std::string& name);

}  // namespace acyclic
