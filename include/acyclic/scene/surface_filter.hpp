#pragma once
/// @file
/// Which scene triangles a limb may touch, by the direction of their outward normal: one
/// definition for the reachability condition (eq. 5), candidate retrieval, the nearest surface
/// point and `acyclic verify` (the problem file's `surface_filters`, docs/problem-format.md).
#include "acyclic/core/types.hpp"

namespace acyclic {

/// Triangles whose outward world normal is within `maxAngle` (rad) of `up`. The default (pi)
/// accepts every orientation (hands); legs typically use 45 degrees (0.785398).
struct SurfaceFilter {
  double maxAngle = 3.14159265358979323846;
  Vec3 up = Vec3::UnitZ();
  /// False when every orientation passes (maxAngle >= pi).
  bool restricts() const { return maxAngle < 3.14159265358979323846; }
  bool operator==(const SurfaceFilter& o) const { return maxAngle == o.maxAngle && up == o.up; }
  bool operator!=(const SurfaceFilter& o) const { return !(*this == o); }
};

}  // namespace acyclic
