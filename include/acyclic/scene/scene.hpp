#pragma once
/// @file
/// The scene: the set of obstacles the planner moves in (paper Section III: the environment
/// W made of obstacle meshes, whose surfaces are the candidate contact surfaces), with an FCL
/// dynamic AABB tree as broad phase. Obstacles can be added, removed and moved after
/// construction (the replanning scenario of Section VIII edits the scene and replans); each
/// edit updates the broad phase incrementally instead of rebuilding it.
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/scene/obstacle.hpp"

namespace acyclic {

/// Owns its obstacles (stable addresses: pointers and references to an Obstacle stay valid
/// until it is removed). Queries (scene_query.hpp) only read the scene, so several threads
/// may query one scene at once, each with its own SceneQueryData; edits must not run
/// concurrently with queries.
class Scene {
 public:
  Scene();
  ~Scene();
  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  /// A deep copy (obstacles copied, BVHs shared since they are immutable, own broad phase).
  Scene clone() const;

  /// Adds an obstacle (it gets index size()). @return the stored obstacle.
  /// @throws InputError when an obstacle with the same name exists.
  const Obstacle& add(Obstacle obstacle);
  /// Removes the obstacle; later obstacles' indices shift down by one.
  /// @throws InputError for an unknown name.
  void remove(const std::string& name);
  /// Moves an obstacle to X_WO (world mesh, normals and broad phase updated).
  /// @throws InputError for an unknown name or a non-finite pose.
  void setPose(const std::string& name, const Iso3& X_WO);

  /// @throws InputError("", "obstacle", "unknown obstacle 'NAME'") for unknown names.
  const Obstacle& obstacle(const std::string& name) const;
  const Obstacle& obstacle(std::size_t index) const { return *obstacles_.at(index); }
  /// Index of the named obstacle, -1 if there is none.
  int find(const std::string& name) const;
  bool contains(const std::string& name) const { return find(name) >= 0; }
  std::size_t size() const { return obstacles_.size(); }
  bool empty() const { return obstacles_.empty(); }

  /// Union of the obstacles' world bounds (empty box when the scene is empty).
  Eigen::AlignedBox3d bounds() const;
  /// Total number of triangles over all obstacles.
  std::size_t triangleCount() const;

  /// The broad phase over every obstacle's collision object (user data = const Obstacle*).
  const fcl::DynamicAABBTreeCollisionManagerd& broadPhase() const { return *manager_; }

 private:
  void reindex();
  std::vector<std::unique_ptr<Obstacle>> obstacles_;
  std::unordered_map<std::string, std::size_t> byName_;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager_;
};

}  // namespace acyclic
