#pragma once
/// @file
/// A root configuration q0 of the paper (Section IV): the SE(3) placement of the robot's root
/// body in the world plus the values of the extra root joints planned with it by P1 (the
/// joints listed in RobotDescription::extraRootJoints, in that order).
#include "acyclic/core/types.hpp"

namespace acyclic {

/// Most extra root joints a RootConfiguration holds without allocating (a humanoid's chest
/// and head joints are 4).
constexpr int kMaxExtraRootJoints = 8;
using ExtraRootJoints = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxExtraRootJoints, 1>;

struct RootConfiguration {
  Vec3 position = Vec3::Zero();         ///< root origin in world (m)
  Quat orientation = Quat::Identity();  ///< root orientation in world (unit)
  ExtraRootJoints extraJoints;          ///< values of the extra root joints (rad or m)

  RootConfiguration() = default;
  RootConfiguration(const Vec3& p, const Quat& q, const ExtraRootJoints& extra = ExtraRootJoints())
      : position(p), orientation(q.normalized()), extraJoints(extra) {}
  /// X_WR: placement of the root body in the world.
  Iso3 placement() const {
    Iso3 X = Iso3::Identity();
    X.linear() = orientation.toRotationMatrix();
    X.translation() = position;
    return X;
  }
};

}  // namespace acyclic
