#pragma once
// Problems built in code for the calibration and replanning tests (data/problems/hrp2_stairs.yaml
// with smaller sample databases).
#include <map>
#include <memory>
#include <string>

#include "acyclic/core/se3.hpp"
#include "acyclic/planner/problem.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_io.hpp"

namespace acyclic::test {

inline std::shared_ptr<const RobotDescription> scenarioRobot(const std::string& name) {
  static std::map<std::string, std::shared_ptr<const RobotDescription>> cache;
  auto& slot = cache[name];
  if (!slot)
    slot = std::make_shared<RobotDescription>(
        loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/" + name + "/" + name + ".yaml"));
  return slot;
}

/// HRP-2 on the stairs of data/scenes/stairs.yaml: feet (required) and right arm.
inline Problem stairsProblem(std::uint64_t seed, int samples = 3000) {
  Problem p;
  p.name = "hrp2_stairs";
  p.robot = scenarioRobot("hrp2");
  p.scene = std::make_shared<Scene>(loadScene(std::string(ACYCLIC_DATA_DIR) + "/scenes/stairs.yaml"));
  const RobotDescription& d = *p.robot;
  p.limbs = {d.limbIndex("rleg"), d.limbIndex("lleg"), d.limbIndex("rarm")};
  for (const Limb& l : d.limbs) p.heuristics.push_back(l.heuristic);
  p.heuristics[static_cast<std::size_t>(d.limbIndex("rarm"))] = "efort";
  p.requiredLimbs = {"rleg", "lleg"};
  SurfaceFilter legs;
  legs.maxAngle = 30.0 * 3.14159265358979323846 / 180.0;
  p.surfaceFilters = {{"rleg", legs}, {"lleg", legs}};
  ExtraRootJoints extra(2);
  extra << 0, 0;
  p.start = RootConfiguration(Vec3(0, 0, 0.6487), Quat::Identity(), extra);
  p.goal = RootConfiguration(Vec3(2.1, 0, 1.0987), Quat::Identity(), extra);
  p.positionBounds = Eigen::AlignedBox3d(Vec3(-0.5, -0.5, 0.55), Vec3(2.6, 0.5, 1.2));
  p.rpyLower = Vec3(-0.1, -0.1, -0.3);
  p.rpyUpper = Vec3(0.1, 0.1, 0.3);
  p.parameters.samples = samples;
  p.parameters.seed = seed;
  p.parameters.timeLimit = 60;
  return p;
}

// HyQ on a flat floor (top at z = 0), walking `distance` forward from the standing posture.
inline Problem hyqFlatProblem(double distance, std::uint64_t seed) {
  Problem p;
  p.name = "hyq_flat_walk";
  p.robot = scenarioRobot("hyq");
  auto scene = std::make_shared<Scene>();
  scene->add(Obstacle::box("floor", Vec3(6, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  p.scene = scene;
  for (int k = 0; k < 4; ++k) p.limbs.push_back(k);
  for (const Limb& l : p.robot->limbs) p.heuristics.push_back(l.heuristic);
  const double z = 0.59257;  // the standing posture's root height (hyq.yaml)
  p.start = RootConfiguration(Vec3(0, 0, z), Quat::Identity());
  p.goal = RootConfiguration(Vec3(distance, 0, z), Quat::Identity());
  p.positionBounds = Eigen::AlignedBox3d(Vec3(-0.5, -0.5, 0.45), Vec3(distance + 0.5, 0.5, 0.7));
  p.rpyLower = Vec3(-0.1, -0.1, -0.2);
  p.rpyUpper = Vec3(0.1, 0.1, 0.2);
  p.surfaceFilters = {};
  p.parameters.scale = 1.0;
  p.parameters.step = 0.15;  // the paper's 15 cm between postures
  p.parameters.samples = 3000;
  p.parameters.seed = seed;
  p.parameters.timeLimit = 60;
  return p;
}

}  // namespace acyclic::test
