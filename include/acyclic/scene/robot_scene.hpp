#pragma once
/// @file
/// Robot against scene: collision and distance of the robot's link geometries
/// (RobotCollisionModel, placed by RobotCollisionData::update for one configuration)
/// against the scene's obstacles. This is the collision test of every generated contact
/// configuration (paper Algorithm 1, "collision-free" in Section V-C) and of the trunk
/// during the guide path (Section IV).
#include <vector>

#include "acyclic/robot/self_collision.hpp"
#include "acyclic/scene/scene_query.hpp"

namespace acyclic {

struct RobotSceneRequest {
  /// Geometry ids (indices of RobotCollisionModel::geometries()) to test; nullptr: every
  /// geometry. Build it once per limb / link set, e.g. with
  /// RobotCollisionModel::geometriesOfJoints (the request only points to it).
  const std::vector<int>* geometries = nullptr;
  /// Hit count and obstacle filter (e.g. contact surfaces only).
  CollisionRequest collision;
};

/// CollisionResult of the robot: `object` and each hit's `object` are geometry ids.
struct RobotSceneResult : CollisionResult {
  int geometry = -1;  ///< first colliding geometry (= object)
  int frame = -1;     ///< its link frame id (RobotModel::frame)
  int joint = -1;     ///< the body (joint id) moving it
  void clear() {
    CollisionResult::clear();
    geometry = frame = joint = -1;
  }
};

struct RobotSceneDistanceRequest {
  const std::vector<int>* geometries = nullptr;  ///< as RobotSceneRequest::geometries
  DistanceRequest distance;
};

/// DistanceResult of the robot: `object` is the nearest geometry id.
struct RobotSceneDistanceResult : DistanceResult {
  int geometry = -1, frame = -1, joint = -1;
  void clear() { *this = RobotSceneDistanceResult(); }
};

/// Does the robot (all geometries or a subset) intersect the scene? Needs
/// collisionData.update() for the current configuration. Allocation as scene_query.hpp.
/// @return result.collision.
bool collideRobot(const Scene& scene, const RobotCollisionModel& collisionModel,
                  const RobotCollisionData& collisionData, const RobotSceneRequest& request, RobotSceneResult& result,
                  SceneQueryData& data);

/// Minimum distance from the robot's geometries (or a subset) to the scene, 0 on contact.
/// @return result.distance.
double distanceRobot(const Scene& scene, const RobotCollisionModel& collisionModel,
                     const RobotCollisionData& collisionData, const RobotSceneDistanceRequest& request,
                     RobotSceneDistanceResult& result, SceneQueryData& data);

}  // namespace acyclic
