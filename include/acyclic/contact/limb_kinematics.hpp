#pragma once
/// @file
/// Kinematics of one limb's joint chain on its own (paper Sec. V-C: the limb samples and the IK
/// projection move the limb's joints only, the root and the other limbs stay fixed), and the
/// damped-least-squares inverse kinematics that projects a limb sample onto a contact.
///
/// Frames: W world; P the body carrying the limb's root joint (its parent body), placed in W by
/// the caller (`setBase`, from forward kinematics of the whole robot); L the limb-root frame =
/// P * X_PJ of the root joint at q = 0 (the frame the ROMs and the sample database use); E the
/// effector frame (Limb::effectorFrame); C the contact frame: origin at the contact point
/// (Limb::effectorOffset in E), z = Limb::contactNormal, x = E's x axis made orthogonal to z.
///
/// Sizes: a limb has at most kMaxLimbJoints joints; every buffer is fixed-capacity, so no
/// function here allocates after construction (tested with a counting allocator).
#include <Eigen/Core>

#include "acyclic/core/types.hpp"
#include "acyclic/robot/limb.hpp"
#include "acyclic/robot/robot_model.hpp"

namespace acyclic {

/// Most joints a limb may have (HRP-2 arms and legs: 6, HyQ legs: 3).
constexpr int kMaxLimbJoints = 12;

using LimbVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxLimbJoints, 1>;
using LimbJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxLimbJoints>;

/// The joint chain of a limb with its own forward kinematics and Jacobian (allocation-free).
/// Immutable description + mutable state of the last `update` (one per caller/thread).
class LimbChain {
 public:
  /// @throws Error when the limb has more than kMaxLimbJoints joints, a joint type other than
  /// revolute/continuous/prismatic, or a chain that is not a path (joints[i+1] child of joints[i]).
  LimbChain(const RobotModel& model, const Limb& limb);

  int size() const { return n_; }
  const Limb& limb() const { return *limb_; }
  /// Joint limits of the chain (continuous joints: ±inf).
  const LimbVector& lower() const { return lower_; }
  const LimbVector& upper() const { return upper_; }
  /// The body (joint id) carrying the limb's root joint: setBase takes its world placement.
  int parentJoint() const { return rootParent_; }
  /// X_PL: the limb-root frame in the root joint's parent body.
  const Iso3& X_PL() const { return X_PL_; }
  /// X_EC: the contact frame in the effector frame.
  const Iso3& X_EC() const { return X_EC_; }

  /// Places the parent body P in the world (from forwardKinematics: data.X_WJ[parent]).
  void setBase(const Iso3& X_WP);
  /// X_WL of the current base.
  Iso3 X_WL() const { return X_WP_ * X_PL_; }

  /// Chain FK for limb joint values qLimb (size size()): fills the world placements of every
  /// chain joint and of the effector / contact frames.
  void update(const LimbVector& qLimb);
  /// After update: effector frame E and contact frame C in the world.
  const Iso3& X_WE() const { return X_WE_; }
  const Iso3& X_WC() const { return X_WC_; }
  /// After update: 6 x size() Jacobian of the contact point (rows: linear velocity of the point
  /// in world; angular velocity in world) with respect to the limb joints.
  void jacobian(LimbJacobian& J) const;

  /// Clamps qLimb into the joint limits.
  void clamp(LimbVector& qLimb) const;
  /// True when every value lies within [lower - tol, upper + tol].
  bool withinLimits(const LimbVector& qLimb, double tol = 1e-9) const;
  /// Index (in the chain) of the first joint within tol of one of its limits, -1 if none.
  int jointAtLimit(const LimbVector& qLimb, double tol = 1e-6) const;

  /// Reads / writes the limb's entries of a full configuration.
  void get(const VecX& q, LimbVector& qLimb) const;
  void set(const LimbVector& qLimb, VecX& q) const;

 private:
  const Limb* limb_;
  int n_ = 0;
  int rootParent_ = 0;
  Eigen::Matrix<int, kMaxLimbJoints, 1> type_;  // 0 revolute, 1 prismatic
  Iso3 X_PJ_[kMaxLimbJoints];
  Vec3 axis_[kMaxLimbJoints];
  Iso3 X_JE_ = Iso3::Identity();  // effector frame in the last joint's body
  Iso3 X_EC_ = Iso3::Identity();
  Iso3 X_PL_ = Iso3::Identity();
  LimbVector lower_, upper_;
  Iso3 X_WP_ = Iso3::Identity();
  Iso3 X_WJ_[kMaxLimbJoints];
  Iso3 X_WE_ = Iso3::Identity(), X_WC_ = Iso3::Identity();
};

/// What the IK must reach (world frame).
struct IkTarget {
  /// Position: the contact point only (3 rows, point contacts). Pose: the contact point and the
  /// contact frame's orientation (6 rows, surface contacts and MaintainContact).
  enum class Kind { Position, Pose };
  Kind kind = Kind::Position;
  Vec3 position = Vec3::Zero();      ///< target of the contact point (W)
  Mat3 rotation = Mat3::Identity();  ///< target R_WC (Pose only)
};

struct IkParameters {
  double positionTolerance = 1e-4;  ///< m
  double angleTolerance = 1e-3;     ///< rad (Pose)
  int maxIterations = 60;           ///< bound on DLS steps
  double damping = 1e-2;            ///< lambda of J^T (J J^T + lambda^2 I)^-1 e
  double maxStep = 0.4;             ///< largest joint change per step (rad or m), the step is scaled down
  /// Early stop: no relative decrease of the error by stallImprovement over stallIterations
  /// consecutive steps (pressed against joint limits) ends the solve as not converged.
  int stallIterations = 6;
  double stallImprovement = 0.02;
};

struct IkResult {
  bool converged = false;
  int iterations = 0;
  double positionError = 0;  ///< m, at the returned configuration
  double angleError = 0;     ///< rad, at the returned configuration (0 for Position targets)
};

/// Target rotation of the contact frame that aligns the contact normal with the surface normal
/// n_W (unit, outward) by the smallest rotation of the current R_WC: the yaw about the normal of
/// the warm start (the sample) is kept.
Mat3 alignContactRotation(const Mat3& R_WC, const Vec3& n_W);

/// Damped least squares over the limb joints (root and other limbs fixed): starting from qLimb
/// (the warm start, e.g. a sample), iterate dq = J^T (J J^T + lambda^2 I)^-1 e, scale the step to
/// maxStep, clamp to the joint limits; stop when the errors are within tolerance, after
/// maxIterations, or when the error stalls (see IkParameters). qLimb is always within limits on return. Needs
/// chain.setBase first. Allocation-free. @return result.converged.
bool solveIk(LimbChain& chain, const IkTarget& target, const IkParameters& parameters, LimbVector& qLimb,
             IkResult& result);

}  // namespace acyclic
