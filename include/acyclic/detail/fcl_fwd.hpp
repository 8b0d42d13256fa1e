#pragma once
/// @file
/// Forward declarations of the FCL types the light public headers name (obstacle.hpp,
/// scene.hpp, robot_collision.hpp): they hold FCL objects behind pointers, so a planner user
/// does not compile FCL's headers (issue 18: the include cost of planner.hpp). Sources that use
/// the objects include FCL's own headers. The declarations match FCL 0.7 (Debian 12).

namespace fcl {
template <typename S>
class CollisionGeometry;
template <typename S>
class CollisionObject;
template <typename BV>
class BVHModel;
template <typename S_>
class OBBRSS;
template <typename S>
class DynamicAABBTreeCollisionManager;
using CollisionGeometryd = CollisionGeometry<double>;
using CollisionObjectd = CollisionObject<double>;
using OBBRSSd = OBBRSS<double>;
using DynamicAABBTreeCollisionManagerd = DynamicAABBTreeCollisionManager<double>;
}  // namespace fcl
