#pragma once
/// @file
/// SE(3) helpers. Quaternions are written (x, y, z, w) in every file format (ROS and
/// Pinocchio order); Eigen's constructor takes (w, x, y, z), so go through these helpers.
/// Roll-pitch-yaw follow URDF: R = Rz(yaw) * Ry(pitch) * Rx(roll).
#include "acyclic/core/types.hpp"

namespace acyclic {

/// Rotation from URDF roll, pitch, yaw.
Mat3 rotationFromRpy(const Vec3& rpy);
/// URDF roll, pitch, yaw of a rotation (pitch in [-pi/2, pi/2]).
Vec3 rpyFromRotation(const Mat3& R);
/// Quaternion from (x, y, z, w) coefficients.
inline Quat quatFromXyzw(const Vec4& xyzw) { return Quat(xyzw[3], xyzw[0], xyzw[1], xyzw[2]); }
inline Vec4 xyzwFromQuat(const Quat& q) { return Vec4(q.x(), q.y(), q.z(), q.w()); }
/// Isometry from a translation and a rotation.
inline Iso3 makeIso(const Vec3& p, const Mat3& R) {
  Iso3 X = Iso3::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}
inline Iso3 makeIso(const Vec3& p, const Quat& q = Quat::Identity()) { return makeIso(p, q.toRotationMatrix()); }

/// Rotation vector (axis * angle) of R, angle in [0, pi].
Vec3 logSO3(const Mat3& R);
/// Rotation by the rotation vector w.
Mat3 expSO3(const Vec3& w);
/// Skew-symmetric matrix of v (so hat(v) * u = v x u).
inline Mat3 hat(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

}  // namespace acyclic
