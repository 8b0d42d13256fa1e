#pragma once
/// @file
/// Forward kinematics, frame and centre-of-mass Jacobians, and configuration-space helpers
/// (Pinocchio-style algorithms on RobotModel + RobotData).
///
/// Jacobian convention (LOCAL_WORLD_ALIGNED in Pinocchio's terms): for a point P rigidly
/// attached to frame F, `frameJacobian` gives the 6 x nv matrix J with
///   [ dp_P/dt (world) ; omega_F (world) ] = J * v
/// where v is the velocity of the configuration (robot_model.hpp): linear velocity of the root
/// origin in world, angular velocity of the root in world, joint rates. `integrate` and
/// `difference` use the same convention, so a finite difference of FK along `integrate`
/// reproduces J.
///
/// Every function taking a RobotData is allocation-free when called repeatedly with the same
/// data object and outputs of the right size (tested).
#include <vector>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/robot/robot_model.hpp"

namespace acyclic {

/// Per-caller scratch for the kinematic algorithms; build one per thread from the model.
struct RobotData {
  explicit RobotData(const RobotModel& model);

  std::vector<Iso3> X_WJ;           ///< placement of every body (joint frame after motion) in world, size njoints
  std::vector<Iso3> X_WF;           ///< placement of every frame in world, size nframes
  std::vector<Vec3> comW;           ///< world COM of each body (size njoints)
  std::vector<double> subtreeMass;  ///< mass of the subtree of each joint
  std::vector<Vec3> subtreeMc;      ///< sum of m * com (world) over the subtree of each joint
  Vec3 com = Vec3::Zero();          ///< whole-body COM (world), set by centerOfMass
};

/// Placements of every body and frame for configuration q (size nq; the root quaternion
/// is normalised on the fly).
void forwardKinematics(const RobotModel& model, RobotData& data, const VecX& q);

/// Jacobian (6 x nv, rows: linear velocity of the point in world; angular velocity in world)
/// of the point `offset` (expressed in frame F) of frame F. Needs forwardKinematics first.
/// J is resized if needed (no allocation when already 6 x nv).
void frameJacobian(const RobotModel& model, const RobotData& data, int frame, Mat6X& J,
                   const Vec3& offset = Vec3::Zero());

/// World position of the point `offset` (in frame F) — shorthand over data.X_WF.
inline Vec3 framePoint(const RobotData& data, int frame, const Vec3& offset = Vec3::Zero()) {
  return data.X_WF[frame] * offset;
}

/// Whole-body centre of mass in world (needs forwardKinematics); also stored in data.com.
Vec3 centerOfMass(const RobotModel& model, RobotData& data);

/// COM Jacobian (3 x nv): d com / dt = Jcom * v. Needs forwardKinematics. Jcom resized if needed.
void comJacobian(const RobotModel& model, RobotData& data, Mat3X& Jcom);

/// Configuration reached from q after moving with velocity v for dt (root: position + world
/// linear velocity * dt, rotation exp(omega dt) applied on the world side).
VecX integrate(const RobotModel& model, const VecX& q, const VecX& v, double dt = 1.0);
/// The velocity v such that integrate(q0, v, 1) == q1 (root rotation via log on SO(3)).
VecX difference(const RobotModel& model, const VecX& q0, const VecX& q1);

/// Root at the origin with identity orientation, joints at 0 clamped into their limits.
VecX neutralConfiguration(const RobotModel& model);
/// Options of randomConfiguration.
struct RandomConfigurationOptions {
  Eigen::AlignedBox3d rootBounds{Vec3::Constant(-1.0), Vec3::Constant(1.0)};  ///< floating root position box
  double continuousRange = 3.14159265358979323846;  ///< continuous joints drawn in [-range, range]
};
/// Uniform within joint limits; floating root uniform in rootBounds with a uniform quaternion.
VecX randomConfiguration(const RobotModel& model, Rng& rng, const RandomConfigurationOptions& options = {});
/// Joint values clamped to their limits, root quaternion normalised.
VecX clampToLimits(const RobotModel& model, const VecX& q);
/// True when every joint value lies within [lower - tol, upper + tol] (root ignored).
bool withinLimits(const RobotModel& model, const VecX& q, double tol = 1e-9);

/// The root placement of a configuration (identity for a fixed base).
Iso3 rootPlacement(const RobotModel& model, const VecX& q);
/// Writes a root placement into q (floating base only; no effect on a fixed base).
void setRootPlacement(const RobotModel& model, VecX& q, const Iso3& X_WR);

}  // namespace acyclic
