#pragma once
/// @file
/// The per-caller collision data of a robot (one FCL object per geometry of its
/// RobotCollisionModel, robot/robot_collision.hpp, placed in world by update()) and the
/// self-collision test, Model/Data style.
#include <fcl/geometry/collision_geometry.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/collision_request.h>
#include <fcl/narrowphase/collision_result.h>

#include <cstddef>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_collision.hpp"
#include "acyclic/robot/robot_model.hpp"

namespace acyclic {

/// Per-caller collision scratch: one fcl::CollisionObjectd per geometry (same order as
/// RobotCollisionModel::geometries()), placed in world by update().
struct RobotCollisionData {
  explicit RobotCollisionData(const RobotCollisionModel& collisionModel);

  std::vector<fcl::CollisionObjectd> objects;
  /// Sets every object's world transform (and AABB) from forward kinematics; no allocation.
  void update(const RobotModel& model, const RobotCollisionModel& collisionModel, const RobotData& kinematics);

  // Scratch reused by selfCollision (no allocation per call once warmed up).
  std::vector<char> mask;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
};

/// An optional proof stage of selfCollision (e.g. GJK on convex hulls): apart() is true only
/// when pair `pair` (an index into RobotCollisionModel::selfCollisionPairs()) is known not to
/// collide at the objects' current placements; the exact test is then skipped.
class SelfCollisionPrefilter {
 public:
  virtual bool apart(std::size_t pair, const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) = 0;

 protected:
  ~SelfCollisionPrefilter() = default;
};

struct SelfCollisionRequest {
  /// Optional subset of geometry ids: only pairs with at least one geometry in the subset are
  /// tested (e.g. a moving limb against the whole robot). nullptr: all pairs.
  const std::vector<int>* geometries = nullptr;
  /// Optional proof stage run before each exact pair test (nullptr: none).
  SelfCollisionPrefilter* prefilter = nullptr;
};

struct SelfCollisionResult {
  bool collision = false;
  int first = -1, second = -1;  ///< the first colliding pair found (geometry ids), -1 if none
  int pairsTested = 0;
};

/// Self-collision test over the model's pairs, stopping at the first contact. Needs
/// collisionData.update() for the current configuration.
void selfCollision(const RobotModel& model, const RobotCollisionModel& collisionModel,
                   RobotCollisionData& collisionData, const SelfCollisionRequest& request, SelfCollisionResult& result);

}  // namespace acyclic
