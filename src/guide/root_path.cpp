#include "acyclic/guide/root_path.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/core/limits.hpp"

namespace acyclic {

double rootDistance(const RootConfiguration& a, const RootConfiguration& b, const RootDistanceWeights& w) {
  const double dp = (b.position - a.position).norm();
  const double angle = a.orientation.angularDistance(b.orientation);  // in [0, pi]
  const double dr = a.extraJoints.size() == b.extraJoints.size() ? (b.extraJoints - a.extraJoints).norm() : 0.0;
  return w.translation * dp + w.orientation * angle + w.extraJoints * dr;
}

RootConfiguration interpolate(const RootConfiguration& a, const RootConfiguration& b, double t) {
  RootConfiguration out;
  out.position = a.position + t * (b.position - a.position);
  out.orientation = a.orientation.slerp(t, b.orientation).normalized();
  out.extraJoints = a.extraJoints + t * (b.extraJoints - a.extraJoints);
  return out;
}

double RootPath::length(const RootDistanceWeights& w) const {
  double L = 0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) L += rootDistance(waypoints[i - 1], waypoints[i], w);
  return L;
}

RootConfiguration RootPath::at(double s, const RootDistanceWeights& w) const {
  if (waypoints.empty()) return RootConfiguration();
  if (s <= 0) return waypoints.front();
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double d = rootDistance(waypoints[i - 1], waypoints[i], w);
    if (s <= d) return d > 0 ? interpolate(waypoints[i - 1], waypoints[i], s / d) : waypoints[i];
    s -= d;
  }
  return waypoints.back();
}

std::vector<RootConfiguration> RootPath::discretize(double step, const RootDistanceWeights& w) const {
  if (!(step > 0) || !std::isfinite(step)) {
    throw InputError("", "step", "expected a finite step > 0, got " + std::to_string(step));
  }
  std::vector<RootConfiguration> keys;
  if (waypoints.empty()) return keys;
  // The key count is length / step: bounded before any is made (a tiny step on a long path
  // would otherwise fill the memory; below ~1e-16 of the length, `next += step` stalls).
  const double count = length(w) / step;
  if (!(count <= limits::kMaxKeyConfigurations))
    throw InputError("", "parameters.step",
                     "a step of " + formatNumber(step) + " on a guide path of length " + formatNumber(length(w)) +
                         " makes more than " + std::to_string(limits::kMaxKeyConfigurations) +
                         " key configurations (resource policy, docs/reliability.md)");
  keys.push_back(waypoints.front());
  double next = step;  // arc length of the next key
  double s0 = 0;       // arc length at the start of segment i
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double d = rootDistance(waypoints[i - 1], waypoints[i], w);
    // Keys closer than 1e-9 * step to the end are left to the final waypoint.
    while (next < s0 + d - 1e-9 * step) {
      keys.push_back(interpolate(waypoints[i - 1], waypoints[i], (next - s0) / d));
      next += step;
    }
    s0 += d;
  }
  if (waypoints.size() > 1) keys.push_back(waypoints.back());
  return keys;
}

}  // namespace acyclic
