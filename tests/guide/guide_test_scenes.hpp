#pragma once
// Scenes and robots shared by the guide tests and the reachability/guide benchmarks.
#include <cmath>
#include <string>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/guide/guide_planner.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_io.hpp"

namespace acyclic::testing {

struct RobotVolumes {
  RobotDescription description;
  ReachabilityVolumes volumes;
};

/// Robot description + W^k built from the URDF (samples per limb, seed 1, 38 faces).
inline RobotVolumes makeRobotVolumes(const std::string& robot, long samples) {
  RobotVolumes r{loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/" + robot + "/" + robot + ".yaml"), {}};
  RomParameters p;
  p.samples = samples;
  p.seed = 1;
  std::vector<ConvexPolytope> roms;
  for (int k = 0; k < static_cast<int>(r.description.limbs.size()); ++k) {
    roms.push_back(buildRom(r.description, k, p).rom);
  }
  r.volumes = ReachabilityVolumes(r.description, std::move(roms));
  return r;
}

/// Robot description + the shipped ROMs (data/robots/<robot>/roms, built by `acyclic rom` with
/// 100000 samples).
inline RobotVolumes shippedVolumes(const std::string& robot) {
  RobotVolumes r{loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/" + robot + "/" + robot + ".yaml"), {}};
  std::vector<ConvexPolytope> roms;
  for (const auto& l : r.description.limbs) {
    roms.push_back(loadRomMesh(std::string(ACYCLIC_DATA_DIR) + "/robots/" + robot + "/roms/" + l.name + ".obj"));
  }
  r.volumes = ReachabilityVolumes(r.description, std::move(roms));
  return r;
}

/// The paper's scenario 3 stairs (data/scenes/stairs.yaml): three 15 cm steps and a handrail.
inline Scene stairsScene() { return loadScene(std::string(ACYCLIC_DATA_DIR) + "/scenes/stairs.yaml"); }

/// A DRC-style rubble field (paper scenario 4): cinder blocks 0.4 x 0.2 x 0.15 m on a floor,
/// yawed and tilted up to 20 degrees, on a 0.45 x 0.3 m grid for x in [0.6, 2.9], |y| < 0.6.
inline Scene rubbleScene(std::uint64_t seed = 4) {
  Scene s;
  s.add(Obstacle::box("floor", Vec3(8, 4, 0.1), makeIso(Vec3(1.5, 0, -0.05))));
  Rng rng(seed);
  int n = 0;
  for (double x = 0.6; x <= 2.9; x += 0.45) {
    for (double y = -0.6; y <= 0.6 + 1e-9; y += 0.3) {
      const Vec3 rpy(rng.uniform(-0.35, 0.35), rng.uniform(-0.35, 0.35), rng.uniform(-0.6, 0.6));
      const Vec3 p(x + rng.uniform(-0.05, 0.05), y + rng.uniform(-0.05, 0.05), 0.075 + rng.uniform(0, 0.05));
      s.add(Obstacle::box("block" + std::to_string(n++), Vec3(0.4, 0.2, 0.15), makeIso(p, rotationFromRpy(rpy))));
    }
  }
  return s;
}

/// Guide parameters of an upright root (roll and pitch within 0.1 rad, any yaw) within `bounds`.
inline GuideParameters uprightGuide(const Eigen::AlignedBox3d& bounds, std::uint64_t seed, double timeLimit) {
  GuideParameters p;
  p.positionBounds = bounds;
  p.rpyLower = Vec3(-0.1, -0.1, -kPi);
  p.rpyUpper = Vec3(0.1, 0.1, kPi);
  p.seed = seed;
  p.timeLimit = timeLimit;
  return p;
}

/// Guide set-up of HRP-2 on the stairs: upright root (roll, pitch within 0.1 rad), both legs
/// required on surfaces within 45 degrees of horizontal, hands anywhere, s = 1.2.
inline GuideParameters hrp2StairsParameters(const RobotDescription& d, std::uint64_t seed) {
  GuideParameters p = uprightGuide(Eigen::AlignedBox3d(Vec3(-0.5, -0.6, 0.4), Vec3(2.6, 0.6, 1.3)), seed, 10);
  // As setExtraJointBounds (inlined: the reachability benchmark does not link the guide).
  const int n = static_cast<int>(d.extraRootJoints.size());
  p.extraLower.resize(n);
  p.extraUpper.resize(n);
  for (int i = 0; i < n; ++i) {
    p.extraLower[i] = d.model.joint(d.extraRootJoints[static_cast<std::size_t>(i)]).lower;
    p.extraUpper[i] = d.model.joint(d.extraRootJoints[static_cast<std::size_t>(i)]).upper;
  }
  return p;
}
inline ReachabilityRequest hrp2Request() {
  ReachabilityRequest r;
  r.scale = 1.2;
  r.requiredLimbs = {0, 1};
  const SurfaceFilter legs{0.785398};
  r.filters = {legs, legs, SurfaceFilter{}, SurfaceFilter{}};
  return r;
}
inline RootConfiguration hrp2Start() {
  RootConfiguration q(Vec3(0, 0, 0.648702), Quat::Identity());
  q.extraJoints = ExtraRootJoints::Zero(2);
  return q;
}
inline RootConfiguration hrp2Goal() {
  RootConfiguration q(Vec3(2.2, 0, 0.45 + 0.648702), Quat::Identity());
  q.extraJoints = ExtraRootJoints::Zero(2);
  return q;
}

/// HyQ on the rubble: at least one leg on a surface within 45 degrees of horizontal, the
/// trunk box unscaled (s = 1; the paper's 1.2 was chosen for HRP-2), upright root (roll,
/// pitch within 0.1 rad).
inline GuideParameters hyqRubbleParameters(std::uint64_t seed) {
  return uprightGuide(Eigen::AlignedBox3d(Vec3(-0.5, -0.8, 0.4), Vec3(3.8, 0.8, 1.0)), seed, 10);
}
inline ReachabilityRequest hyqRequest() {
  ReachabilityRequest r;
  r.scale = 1.0;
  const SurfaceFilter legs{0.785398};
  r.filters = {legs, legs, legs, legs};
  return r;
}
inline RootConfiguration hyqStart() { return RootConfiguration(Vec3(-0.2, 0, 0.5775), Quat::Identity()); }
inline RootConfiguration hyqGoal() { return RootConfiguration(Vec3(3.4, 0, 0.5775), Quat::Identity()); }

}  // namespace acyclic::testing
