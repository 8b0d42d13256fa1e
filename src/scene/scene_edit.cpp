#include "acyclic/scene/scene_edit.hpp"

#include "acyclic/core/error.hpp"
#include "acyclic/scene/obstacle.hpp"
#include "acyclic/scene/scene.hpp"

namespace acyclic {

SceneEdit SceneEdit::add(Obstacle obstacle) {
  SceneEdit e;
  e.kind = Kind::Add;
  e.name = obstacle.name();
  e.obstacle = std::make_shared<const Obstacle>(std::move(obstacle));
  return e;
}

SceneEdit SceneEdit::remove(std::string name) {
  SceneEdit e;
  e.kind = Kind::Remove;
  e.name = std::move(name);
  return e;
}

SceneEdit SceneEdit::move(std::string name, const Iso3& X_WO) {
  SceneEdit e;
  e.kind = Kind::Move;
  e.name = std::move(name);
  e.pose = X_WO;
  return e;
}

const char* toString(SceneEdit::Kind kind) {
  switch (kind) {
    case SceneEdit::Kind::Add:
      return "add";
    case SceneEdit::Kind::Remove:
      return "remove";
    case SceneEdit::Kind::Move:
      return "move";
  }
  return "?";
}

void applyEdit(Scene& scene, const SceneEdit& edit) {
  switch (edit.kind) {
    case SceneEdit::Kind::Add:
      if (!edit.obstacle) throw InputError("", "obstacle", "edit 'add " + edit.name + "' has no obstacle");
      if (scene.contains(edit.obstacle->name()))
        throw InputError("", "obstacle",
                         "cannot add obstacle '" + edit.obstacle->name() + "': the scene already has one of that name");
      scene.add(*edit.obstacle);
      return;
    case SceneEdit::Kind::Remove:
      scene.remove(edit.name);  // throws the unknown-name error listing the scene's obstacles
      return;
    case SceneEdit::Kind::Move:
      scene.setPose(edit.name, edit.pose);
      return;
  }
}

void applyEdits(Scene& scene, const std::vector<SceneEdit>& edits) {
  for (const SceneEdit& e : edits) applyEdit(scene, e);
}

std::shared_ptr<const Scene> edited(const Scene& scene, const std::vector<SceneEdit>& edits) {
  auto copy = std::make_shared<Scene>(scene.clone());
  applyEdits(*copy, edits);
  return copy;
}

}  // namespace acyclic
