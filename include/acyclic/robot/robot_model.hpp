#pragma once
/// @file
/// The immutable kinematic/inertial model of a robot loaded from URDF (urdfdom), Pinocchio
/// style: a RobotModel is built once and only read; per-caller scratch lives in RobotData
/// (kinematics.hpp).
///
/// Layout (DESIGN.md, issue 2):
/// - Joint 0 is the root joint: `Floating` (nq 7, nv 6) or `Fixed` (nq = nv = 0, fixed base).
///   Its body is the URDF root link. Joints 1..njoints-1 are the URDF's revolute, continuous
///   and prismatic joints in depth-first order, children sorted by joint name. URDF fixed
///   joints are merged: their child link becomes a frame of the parent body, inertias are
///   lumped, and every URDF link remains a frame (FK gives every frame).
/// - q = [x y z qx qy qz qw, joint values] for a floating base (no root part when fixed);
///   v = [linear velocity of the root origin in world, angular velocity in world, joint rates].
///   Continuous joints take one value (the angle) and have limits ±inf.
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/types.hpp"

namespace acyclic {

enum class JointType { Floating, Fixed, Revolute, Continuous, Prismatic };

/// "floating", "fixed", "revolute", "continuous", "prismatic".
const char* jointTypeName(JointType type);

/// A joint of the reduced (fixed joints merged) tree; joint j moves body j.
struct Joint {
  std::string name;  ///< URDF joint name ("root_joint" for joint 0)
  JointType type = JointType::Fixed;
  int parent = -1;               ///< parent joint (= parent body) id; -1 for joint 0
  Iso3 X_PJ = Iso3::Identity();  ///< joint frame at q = 0 in the parent body frame (fixed joints folded in)
  Vec3 axis = Vec3::UnitZ();     ///< unit axis in the joint frame (revolute/continuous/prismatic)
  int idxQ = 0, idxV = 0;        ///< first index in q / v
  int nq = 0, nv = 0;
  double lower = -std::numeric_limits<double>::infinity();  ///< position limits (1-dof joints)
  double upper = std::numeric_limits<double>::infinity();
  double velocityLimit = std::numeric_limits<double>::infinity();
  double effortLimit = std::numeric_limits<double>::infinity();
  int childFrame = -1;  ///< frame of the URDF child link (the body frame)
  // Lumped inertia of the body this joint moves (its link plus links merged by fixed joints).
  double mass = 0;
  Vec3 com = Vec3::Zero();      ///< body COM in the body (= joint) frame
  Mat3 inertia = Mat3::Zero();  ///< body rotational inertia about its COM, body frame axes
};

/// A frame: every URDF link. Placed rigidly on a body (joint).
struct Frame {
  std::string name;              ///< URDF link name
  int joint = 0;                 ///< body (joint id) carrying the frame
  int parentFrame = -1;          ///< frame of the parent URDF link (-1 for the root link)
  std::string parentJointName;   ///< URDF joint leading to this link (empty for the root link)
  Iso3 X_JF = Iso3::Identity();  ///< placement of the frame in its body frame
  double mass = 0;               ///< the URDF link's own inertial (0 when absent)
  Vec3 com = Vec3::Zero();       ///< link COM in the frame
  Mat3 inertia = Mat3::Zero();   ///< link inertia about its COM, frame axes
};

enum class GeometryShape { Box, Cylinder, Sphere, Mesh };

/// One URDF `<collision>` element as parsed (meshes resolved to a file path, not yet loaded;
/// RobotCollisionModel loads them).
struct CollisionElement {
  int frame = 0;                 ///< link frame the element belongs to
  int index = 0;                 ///< rank among the link's collision elements
  std::string name;              ///< URDF `name` attribute, or "LINK/index"
  Iso3 X_FG = Iso3::Identity();  ///< element origin in the link frame
  GeometryShape shape = GeometryShape::Box;
  Vec3 size = Vec3::Zero();   ///< box: full size; cylinder: (radius, length, 0) along z; sphere: (radius, 0, 0)
  std::string meshUri;        ///< mesh: as written in the URDF
  std::string meshPath;       ///< mesh: resolved file path
  Vec3 scale = Vec3::Ones();  ///< mesh: URDF scale
};

/// Options of the URDF loader.
struct UrdfOptions {
  /// Folders searched for `package://NAME/rest`: a folder named NAME, or a folder holding
  /// NAME/; then each entry of ROS_PACKAGE_PATH.
  std::vector<std::string> packageDirs;
  bool floatingBase = true;  ///< root joint floating (7/6) or fixed to the world
};

class RobotModel {
 public:
  /// Parses a URDF file. @throws InputError naming the file (missing, malformed XML with the
  /// parser's message, unsupported joint type, unresolvable mesh URI naming URI + link).
  static RobotModel fromUrdf(const std::string& path, const UrdfOptions& options = {});
  /// Parses URDF text; `name` stands for the file in messages, relative mesh paths resolve
  /// against `name`'s folder.
  static RobotModel fromUrdfString(const std::string& xml, const std::string& name = "<urdf string>",
                                   const UrdfOptions& options = {});

  const std::string& name() const { return name_; }  ///< URDF robot name
  const std::string& urdfPath() const { return urdfPath_; }
  bool hasFloatingBase() const { return floatingBase_; }
  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int njoints() const { return static_cast<int>(joints_.size()); }  ///< including root joint 0
  int nframes() const { return static_cast<int>(frames_.size()); }
  const std::vector<Joint>& joints() const { return joints_; }
  const Joint& joint(int id) const { return joints_.at(id); }
  /// Narrows the limits of a moving 1-dof joint (the robot description's `joint_limits`).
  /// @throws InputError("", "", ...) for a bad joint or lower > upper.
  void setJointLimits(int id, double lower, double upper);
  const std::vector<Frame>& frames() const { return frames_; }
  const Frame& frame(int id) const { return frames_.at(id); }
  const std::vector<CollisionElement>& collisionElements() const { return collisionElements_; }

  /// @throws InputError("", "", "unknown joint 'X' in ROBOT (...)") — callers add file/field.
  int jointId(const std::string& name) const;
  /// @throws InputError naming the unknown frame (link) name.
  int frameId(const std::string& name) const;
  bool hasJoint(const std::string& name) const { return jointIndex_.count(name) > 0; }
  bool hasFrame(const std::string& name) const { return frameIndex_.count(name) > 0; }
  /// True when joint `ancestor` is `j` or lies on the path from the root to `j`.
  bool isAncestor(int ancestor, int j) const;
  /// The moving joints (bodies) of the subtree rooted at `joint`, itself included, in model
  /// order: everything that moves with a limb whose root joint is `joint` (grippers, toes...).
  std::vector<int> subtree(int joint) const;

  /// Sum of all link masses.
  double totalMass() const { return totalMass_; }
  /// Position limits, size nq (floating root: ±inf for xyz, [-1, 1] for the quaternion).
  const VecX& lowerPositionLimit() const { return lower_; }
  const VecX& upperPositionLimit() const { return upper_; }
  /// Name of the configuration entry i (e.g. "root_x", "root_qw", "RLEG_JOINT2").
  std::string qName(int i) const;

 private:
  friend class RobotModelBuilder;
  std::string name_, urdfPath_;
  bool floatingBase_ = true;
  int nq_ = 0, nv_ = 0;
  double totalMass_ = 0;
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;
  std::vector<CollisionElement> collisionElements_;
  std::unordered_map<std::string, int> jointIndex_, frameIndex_;
  VecX lower_, upper_;
};

}  // namespace acyclic
