#pragma once
/// @file
/// Scene edits (the replanning scenario of paper Section VIII: "a stair is added, stepping
/// stones are removed, part of the final staircase is deleted"): add, remove and move obstacles
/// by name. Each is one Scene call (Scene::add / remove / setPose), so the broad phase is
/// updated incrementally (one leaf inserted, removed or refitted), never rebuilt. Read from a
/// problem file's `edits` (docs/problem-format.md).
#include <memory>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/types.hpp"

namespace acyclic {

class Obstacle;  // acyclic/scene/obstacle.hpp
class Scene;     // acyclic/scene/scene.hpp

struct SceneEdit {
  enum class Kind { Add, Remove, Move };
  Kind kind = Kind::Remove;
  std::string name;                          ///< the obstacle (for Add: the new obstacle's name)
  std::shared_ptr<const Obstacle> obstacle;  ///< Add: the obstacle to add (copied into the scene)
  Iso3 pose = Iso3::Identity();              ///< Move: the new X_WO

  static SceneEdit add(Obstacle obstacle);
  static SceneEdit remove(std::string name);
  static SceneEdit move(std::string name, const Iso3& X_WO);
};

/// "add", "remove", "move".
const char* toString(SceneEdit::Kind kind);

/// Applies one edit. @throws InputError("", "obstacle", ...) naming the obstacle: an unknown
/// name (remove, move), a duplicate name (add), an Add without obstacle, a non-finite pose.
void applyEdit(Scene& scene, const SceneEdit& edit);
/// Applies the edits in order; on an error the edits before it stay applied.
void applyEdits(Scene& scene, const std::vector<SceneEdit>& edits);
/// A new scene: a copy of `scene` with the edits applied in order (`scene` is unchanged). How a
/// Problem's scene, shared and immutable (Problem::scene), is edited: problem.scene =
/// edited(*problem.scene, edit.operations). @throws InputError as applyEdit (no scene returned).
std::shared_ptr<const Scene> edited(const Scene& scene, const std::vector<SceneEdit>& edits);

}  // namespace acyclic
