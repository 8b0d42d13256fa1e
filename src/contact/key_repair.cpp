#include "acyclic/contact/key_repair.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "acyclic/contact/contact_sequence_planner.hpp"
#include "acyclic/contact/state.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/guide/root_path.hpp"

namespace acyclic {

namespace {

// The mean outward normal of the contacts that support (within 60 deg of the vertical): the
// direction a trunk standing on them leans towards. Zero when there is none.
Vec3 repairSupportNormal(const State& s) {
  Vec3 n = Vec3::Zero();
  for (const LimbContact& c : s.contacts)
    if (c.normal().z() > 0.5) n += c.normal();
  return n.norm() > 1e-9 ? Vec3(n.normalized()) : Vec3::Zero();
}

// `r` with its root z axis turned towards n by `fraction` of the angle between them, at most
// maxTilt. The yaw is kept (the rotation axis is horizontal when n and z are near vertical).
RootConfiguration repairTilted(const RootConfiguration& r, const Vec3& n, double fraction, double maxTilt) {
  RootConfiguration out = r;
  if (n.isZero()) return out;
  const Vec3 z = r.orientation * Vec3::UnitZ();
  const Vec3 axis = z.cross(n);
  const double s = axis.norm();
  if (s < 1e-9) return out;
  const double angle = std::min(std::atan2(s, z.dot(n)) * fraction, maxTilt);
  out.orientation = (Quat(Eigen::AngleAxisd(angle, axis / s)) * r.orientation).normalized();
  return out;
}

bool withinRepairBounds(const KeyRepairParameters& p, const RootConfiguration& r) {
  if (!p.positionBounds.isEmpty() && !p.positionBounds.contains(r.position)) return false;
  const Vec3 rpy = rpyFromRotation(r.orientation.toRotationMatrix());
  for (int i = 0; i < 3; ++i)
    if (rpy[i] < p.rpyLower[i] - 1e-12 || rpy[i] > p.rpyUpper[i] + 1e-12) return false;
  return true;
}

}  // namespace

std::vector<RootConfiguration> keyRepairCandidates(const KeyRepairParameters& p, const State& previous,
                                                   const std::vector<RootConfiguration>& keys, std::size_t key) {
  std::vector<RootConfiguration> out;
  if (key >= keys.size() || p.maxCandidates <= 0) return out;
  const RootConfiguration& k = keys[key];
  const Vec3 n = repairSupportNormal(previous);
  const double h = p.heightStep;
  auto up = [](RootConfiguration r, double dz) {
    r.position.z() += dz;
    return r;
  };
  auto along = [&](double f) {  // f < 0: back towards the previous key, f > 0: towards the next
    if (f < 0) return interpolate(k, key > 0 ? keys[key - 1] : previous.root, -f);
    if (key + 1 < keys.size()) return interpolate(k, keys[key + 1], f);
    return k;
  };
  // Deterministic candidates first: what a stepping leg most often misses is height (a root too
  // high to reach down, too low to clear a step), then the trunk's tilt on slopes, then timing.
  std::vector<RootConfiguration> ordered = {
      up(k, -h),
      up(k, -2 * h),
      up(k, h),
      repairTilted(k, n, 1.0, p.maxTilt),
      up(repairTilted(k, n, 1.0, p.maxTilt), -h),
      along(-p.alongFraction),
      key + 1 < keys.size() ? along(p.alongFraction) : up(k, -3 * h),
      up(k, 2 * h),
  };
  // Then seeded random ones in the same neighbourhood.
  Rng rng = Rng(p.seed).split(0x6b6579ULL + key);  // "key"
  const int random = std::max(0, p.maxCandidates - static_cast<int>(ordered.size()));
  for (int i = 0; i < random; ++i) {
    RootConfiguration r = along(rng.uniform(-p.alongFraction, p.alongFraction));
    r = repairTilted(r, n, rng.uniform(), p.maxTilt);
    r.position.z() += rng.uniform(-2 * h, 2 * h);
    ordered.push_back(r);
  }
  for (const RootConfiguration& r : ordered) {
    if (static_cast<int>(out.size()) >= p.maxCandidates) break;
    if (rootDistance(r, k) < 1e-9 || !withinRepairBounds(p, r)) continue;
    if (p.rootValid && !p.rootValid(r)) continue;
    out.push_back(r);
  }
  return out;
}

std::optional<RootConfiguration> repairKey(ContactSequencePlanner& planner, const KeyRepairParameters& p, int maxTries,
                                           std::vector<State>& states, const std::vector<RootConfiguration>& keys,
                                           std::size_t key, KeyRepairCounts& counts) {
  if (!p.enabled || states.empty() || counts.repaired >= p.maxRepairs) return std::nullopt;
  ++counts.attempts;
  const std::size_t keep = states.size();
  for (const RootConfiguration& candidate : keyRepairCandidates(p, states.back(), keys, key)) {
    ++counts.candidates;
    for (int tries = 0;; ++tries) {
      State next;
      if (planner.genFullBody(states.back(), candidate, next, static_cast<int>(key))) {
        states.push_back(std::move(next));
        ++counts.repaired;
        return candidate;
      }
      State intermediate;
      if (tries >= maxTries ||
          !planner.intermediateContactState(states.back(), intermediate, static_cast<int>(key), &candidate))
        break;
      states.push_back(std::move(intermediate));
    }
    states.resize(keep);  // this candidate's intermediate states are dropped
  }
  return std::nullopt;
}

RootPath spliceRepairedKeys(const RootPath& guide, const std::vector<RootConfiguration>& original,
                            const std::vector<RootConfiguration>& keys, const std::vector<int>& repaired) {
  if (repaired.empty() || guide.size() < 2 || original.size() != keys.size()) return guide;
  // Arc length of each waypoint, and of each original key (nearest point of the path sampled
  // every 1e-3 of weighted length: the keys were cut from it).
  std::vector<double> wArc(guide.size(), 0.0);
  for (std::size_t i = 1; i < guide.size(); ++i)
    wArc[i] = wArc[i - 1] + rootDistance(guide.waypoints[i - 1], guide.waypoints[i]);
  const double length = wArc.back();
  const int n = std::max(1, static_cast<int>(std::ceil(length / 1e-3)));
  std::vector<RootConfiguration> samples;
  samples.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) samples.push_back(guide.at(length * i / n));
  std::vector<double> kArc(original.size(), 0.0);
  const RootDistanceWeights w;
  for (std::size_t k = 0; k < original.size(); ++k) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= n; ++i) {
      const RootConfiguration& x = samples[static_cast<std::size_t>(i)];
      // The translation term alone bounds the distance from below (the other terms are >= 0,
      // and adding them cannot round below it): most samples are skipped without the rotation.
      if (w.translation * (original[k].position - x.position).norm() >= best) continue;
      const double d = rootDistance(x, original[k], w);
      if (d < best) {
        best = d;
        kArc[k] = length * i / n;
      }
    }
  }
  std::vector<char> isRepaired(keys.size(), 0);
  for (int r : repaired)
    if (r >= 0 && r < static_cast<int>(keys.size())) isRepaired[static_cast<std::size_t>(r)] = 1;
  RootPath out;
  out.waypoints.push_back(keys.front());
  for (std::size_t k = 1; k < keys.size(); ++k) {
    if (!isRepaired[k - 1] && !isRepaired[k])
      for (std::size_t i = 0; i < guide.size(); ++i)
        if (wArc[i] > kArc[k - 1] + 1e-9 && wArc[i] < kArc[k] - 1e-9) out.waypoints.push_back(guide.waypoints[i]);
    out.waypoints.push_back(keys[k]);
  }
  // The guide beyond the last key (none: the last key is the goal).
  for (std::size_t i = 0; i < guide.size(); ++i)
    if (wArc[i] > kArc.back() + 1e-9) out.waypoints.push_back(guide.waypoints[i]);
  return out;
}

}  // namespace acyclic
