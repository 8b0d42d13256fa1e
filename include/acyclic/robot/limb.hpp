#pragma once
/// @file
/// A limb of the robot (paper Sec. III: the k-th limb with its effector, contact type and
/// heuristic): the joint chain from a root joint to an effector frame and how it touches
/// the environment.
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/robot/robot_model.hpp"

namespace acyclic {

enum class ContactType { Point, Surface };

/// "point" / "surface".
const char* contactTypeName(ContactType type);

struct Limb {
  std::string name;
  int rootJoint = -1;         ///< first joint of the chain
  std::vector<int> joints;    ///< the chain root_joint ... last joint moving the effector frame, root first
  std::vector<int> qIndices;  ///< configuration indices of those joints
  std::vector<int> vIndices;  ///< velocity indices of those joints
  int effectorFrame = -1;
  Vec3 effectorOffset = Vec3::Zero();  ///< contact point in the effector frame
  /// Contact normal in the effector frame: the direction, seen from the effector, that points
  /// out of the contact surface into the robot; at contact it equals the environment surface's
  /// outward normal (for a foot standing on flat ground: +z of the ankle frame = world up).
  Vec3 contactNormal = Vec3::UnitZ();
  ContactType contactType = ContactType::Point;
  Eigen::Vector2d soleSize = Eigen::Vector2d::Zero();  ///< full size (x, y) in the effector frame, surface contacts
  /// The description's default contact heuristic, a name of the contact layer
  /// (contact/heuristic.hpp: manipulability | efort | reference), checked there; a problem may
  /// choose another per limb (Problem::heuristics).
  std::string heuristic = "manipulability";
  std::string romPath;  ///< optional user-supplied reachable-volume mesh (limb-root frame), resolved path
  /// Contact zone (docs/contact-generation.md, "Contact acceptance"): while the limb is in
  /// contact, its geometries may touch contact surfaces only at points inside the zone: the sole
  /// rectangle grown by zoneMargin, within zoneMargin of the surface plane (surface contacts), or
  /// the ball of radius contactRadius + zoneMargin about the contact point (point contacts).
  double contactRadius = 0.05;  ///< m, point contacts
  double zoneMargin = 0.02;     ///< m
  /// Frames (links) outside the limb's subtree whose geometries also obey the limb's zone
  /// (the description's `contact_links`; the subtree of root_joint is always included).
  std::vector<int> contactFrames;
  /// The body (joint id) carrying the effector frame through fixed joints: the effector.
  int effectorBody = -1;
};

/// Builds the chain of a limb. @throws InputError("", "", ...) naming the unknown joint or
/// frame, or the frame that is not below the root joint (callers add file and field).
Limb makeLimb(const RobotModel& model, const std::string& name, const std::string& rootJoint,
              const std::string& effectorFrame);

}  // namespace acyclic
