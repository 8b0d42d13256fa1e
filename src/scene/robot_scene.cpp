#include "acyclic/scene/robot_scene.hpp"

namespace acyclic {

namespace {
const std::vector<int> kAll;  // empty subset: every object
}

bool collideRobot(const Scene& scene, const RobotCollisionModel& collisionModel,
                  const RobotCollisionData& collisionData, const RobotSceneRequest& request, RobotSceneResult& result,
                  SceneQueryData& data) {
  result.clear();
  const std::vector<int>& subset = request.geometries ? *request.geometries : kAll;
  // A caller-provided empty subset means "no geometry", not "all".
  if (request.geometries && subset.empty()) return false;
  collide(scene, collisionData.objects, subset, request.collision, result, data);
  if (result.collision) {
    const RobotGeometry& g = collisionModel.geometry(result.object);
    result.geometry = result.object;
    result.frame = g.frame;
    result.joint = g.joint;
  }
  return result.collision;
}

double distanceRobot(const Scene& scene, const RobotCollisionModel& collisionModel,
                     const RobotCollisionData& collisionData, const RobotSceneDistanceRequest& request,
                     RobotSceneDistanceResult& result, SceneQueryData& data) {
  result.clear();
  const std::vector<int>& subset = request.geometries ? *request.geometries : kAll;
  if (request.geometries && subset.empty()) return result.distance;
  distance(scene, collisionData.objects, subset, request.distance, result, data);
  if (result.object >= 0) {
    const RobotGeometry& g = collisionModel.geometry(result.object);
    result.geometry = result.object;
    result.frame = g.frame;
    result.joint = g.joint;
  }
  return result.distance;
}

}  // namespace acyclic
