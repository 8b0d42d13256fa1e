#pragma once
// Private (scene, planner): one obstacle against one FCL object, whatever hierarchy the
// obstacle has (obstacle_bvh.hpp).
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

#include "acyclic/scene/obstacle.hpp"
#include "acyclic/scene/scene_query.hpp"

namespace acyclic::detail {

/// fcl::collide(obstacle, query, request, result) (contacts: b1 the obstacle's triangle, b2 the
/// query's triangle for a mesh query), also for a compact obstacle. With a region, contacts
/// inside it may be left out (the traversal does not descend nodes whose contacts can only lie
/// inside). Primitive queries use the libccd solver with request.gjk_tolerance.
/// @throws InputError for a query geometry a compact obstacle cannot be tested against.
std::size_t collideObstacle(const Obstacle& obstacle, const fcl::CollisionObjectd& query,
                            const fcl::CollisionRequestd& request, fcl::CollisionResultd& result,
                            const ContactRegion* region, SceneQueryData& data);

}  // namespace acyclic::detail
