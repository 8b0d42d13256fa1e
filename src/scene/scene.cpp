#include "acyclic/scene/scene.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>

#include "acyclic/core/error.hpp"

namespace acyclic {

Scene::Scene() : manager_(std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>()) {}
Scene::~Scene() = default;
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;

Scene Scene::clone() const {
  Scene s;
  for (const auto& o : obstacles_) s.add(*o);
  return s;
}

const Obstacle& Scene::add(Obstacle obstacle) {
  if (byName_.count(obstacle.name()))
    throw InputError("", "obstacles", "duplicate obstacle name '" + obstacle.name() + "'");
  auto stored = std::make_unique<Obstacle>(std::move(obstacle));
  stored->index_ = static_cast<int>(obstacles_.size());
  stored->object_->setUserData(stored.get());
  stored->object_->computeAABB();
  manager_->registerObject(stored->object_.get());
  manager_->setup();
  byName_.emplace(stored->name(), obstacles_.size());
  obstacles_.push_back(std::move(stored));
  return *obstacles_.back();
}

void Scene::remove(const std::string& name) {
  const int i = find(name);
  if (i < 0) obstacle(name);  // throws the unknown-name error
  manager_->unregisterObject(obstacles_[i]->object_.get());
  manager_->setup();
  obstacles_.erase(obstacles_.begin() + i);
  reindex();
}

void Scene::setPose(const std::string& name, const Iso3& X_WO) {
  const int i = find(name);
  if (i < 0) obstacle(name);
  Obstacle& o = *obstacles_[i];
  o.setPose(X_WO);
  manager_->update(o.object_.get());  // refits this leaf only
  manager_->setup();
}

const Obstacle& Scene::obstacle(const std::string& name) const {
  const int i = find(name);
  if (i < 0) {
    std::string known;
    for (const auto& o : obstacles_) known += (known.empty() ? "" : ", ") + o->name();
    throw InputError("", "obstacle",
                     "unknown obstacle '" + name + "' (scene has: " + (known.empty() ? "none" : known) + ")");
  }
  return *obstacles_[i];
}

int Scene::find(const std::string& name) const {
  const auto it = byName_.find(name);
  return it == byName_.end() ? -1 : static_cast<int>(it->second);
}

Eigen::AlignedBox3d Scene::bounds() const {
  Eigen::AlignedBox3d b;
  b.setEmpty();
  for (const auto& o : obstacles_) b.extend(o->bounds());
  return b;
}

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const auto& o : obstacles_) n += o->triangleCount();
  return n;
}

void Scene::reindex() {
  byName_.clear();
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    obstacles_[i]->index_ = static_cast<int>(i);
    byName_.emplace(obstacles_[i]->name(), i);
  }
}

}  // namespace acyclic
