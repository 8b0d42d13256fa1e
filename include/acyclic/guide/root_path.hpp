#pragma once
/// @file
/// The guide path of P1 (paper Section IV): a continuous path of root configurations, the
/// paper's weighted distance between them (0.7 translation, 0.3 orientation) and its
/// discretisation into the key root configurations P2 generates contacts for.
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/reachability/root_configuration.hpp"

namespace acyclic {

/// Weights of the root distance (paper Section IV: "weighted 6D distance, 0.7 translation,
/// 0.3 orientation"): d = translation * |p1 - p0| + orientation * angle(R0^T R1)
/// + extraJoints * |r1 - r0|, angle in [0, pi] rad, positions in m.
struct RootDistanceWeights {
  double translation = 0.7;
  double orientation = 0.3;
  double extraJoints = 0.3;  ///< extra root joints count like orientation by default
};

/// Weighted distance between two root configurations (a metric; extra joints of equal size).
double rootDistance(const RootConfiguration& a, const RootConfiguration& b, const RootDistanceWeights& w = {});

/// Linear interpolation of position and extra joints, shortest-arc slerp of the orientation;
/// t in [0, 1]. The guide planner's motion validation uses the same interpolation.
RootConfiguration interpolate(const RootConfiguration& a, const RootConfiguration& b, double t);

/// A piecewise-"linear" root path (segments interpolated as by interpolate()).
struct RootPath {
  std::vector<RootConfiguration> waypoints;

  bool empty() const { return waypoints.empty(); }
  std::size_t size() const { return waypoints.size(); }
  /// Sum of the weighted segment lengths.
  double length(const RootDistanceWeights& w = {}) const;
  /// The configuration at weighted arc length s (clamped to [0, length]).
  RootConfiguration at(double s, const RootDistanceWeights& w = {}) const;
  /// Key configurations every `step` of weighted length, the first waypoint first and the
  /// last waypoint last (the last interval may be shorter than step). step > 0.
  /// @throws InputError naming `step` when step <= 0 or is not finite.
  std::vector<RootConfiguration> discretize(double step, const RootDistanceWeights& w = {}) const;
};

}  // namespace acyclic
