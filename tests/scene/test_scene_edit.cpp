// Scene edits (scene/scene_edit.hpp): add, remove and move change the collision answers; unknown
// and duplicate names are errors naming the obstacle.
#include "acyclic/scene/scene_edit.hpp"

#include <fcl/geometry/shape/box.h>
#include <gtest/gtest.h>

#include "acyclic/core/error.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/scene/scene_query.hpp"

using namespace acyclic;

namespace {
// Does a 10 cm cube at p touch the scene? (collision is surface based: the cube straddles faces)
bool hits(const Scene& scene, const Vec3& p, std::string* obstacle = nullptr) {
  fcl::CollisionObjectd o(std::make_shared<fcl::Boxd>(0.1, 0.1, 0.1), fcl::Transform3d(Eigen::Translation3d(p)));
  o.computeAABB();
  SceneQueryData data;
  CollisionResult result;
  const bool c = collide(scene, o, CollisionRequest{}, result, data);
  if (c && obstacle) *obstacle = scene.obstacle(static_cast<std::size_t>(result.obstacle)).name();
  return c;
}

Scene twoBoxes() {
  Scene s;
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  s.add(Obstacle::box("crate", Vec3(0.4, 0.4, 0.4), makeIso(Vec3(1, 0, 0.2))));
  return s;
}
}  // namespace

TEST(SceneEdit, AddRemoveMoveChangeCollisionAnswers) {
  Scene s = twoBoxes();
  const Vec3 crateTop(1, 0, 0.4), elsewhere(-1, 1, 0.6), above(-1, 1, 0.3);
  std::string which;
  ASSERT_TRUE(hits(s, crateTop, &which));
  EXPECT_EQ(which, "crate");
  EXPECT_FALSE(hits(s, above));

  // Add: a box whose top face is at `above`.
  applyEdit(s, SceneEdit::add(Obstacle::box("stair", Vec3(0.3, 0.3, 0.3), makeIso(Vec3(-1, 1, 0.15)))));
  EXPECT_EQ(s.size(), 3u);
  ASSERT_TRUE(hits(s, above, &which));
  EXPECT_EQ(which, "stair");

  // Remove: the crate's top is free space again, and indices shift down.
  applyEdit(s, SceneEdit::remove("crate"));
  EXPECT_FALSE(hits(s, crateTop));
  EXPECT_EQ(s.find("stair"), 1);
  EXPECT_FALSE(s.contains("crate"));

  // Move: the stair goes under `elsewhere`... and leaves `above`.
  applyEdit(s, SceneEdit::move("stair", makeIso(Vec3(-1, 1, 0.45))));
  EXPECT_TRUE(hits(s, elsewhere));
  EXPECT_FALSE(hits(s, Vec3(-1, 1, 0.2)));  // inside the box now: no face (surface-based)
  EXPECT_TRUE(hits(s, Vec3(-1, 1, 0.3)));   // its bottom face
  // The floor never changed.
  EXPECT_TRUE(hits(s, Vec3(0, 0, 0)));
}

TEST(SceneEdit, UnknownAndDuplicateNamesAreErrors) {
  Scene s = twoBoxes();
  try {
    applyEdit(s, SceneEdit::remove("cratee"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown obstacle 'cratee' (scene has: floor, crate)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(applyEdit(s, SceneEdit::move("nothing", Iso3::Identity())), InputError);
  try {
    applyEdit(s, SceneEdit::add(Obstacle::box("crate", Vec3(1, 1, 1))));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot add obstacle 'crate'"), std::string::npos) << e.what();
  }
  Iso3 bad = Iso3::Identity();
  bad.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(applyEdit(s, SceneEdit::move("crate", bad)), InputError);
  // Nothing was changed by the failed edits.
  EXPECT_EQ(s.size(), 2u);
  EXPECT_TRUE(hits(s, Vec3(1, 0, 0.4)));
  // applyEdits stops at the first error, the earlier edits applied.
  EXPECT_THROW(applyEdits(s, {SceneEdit::remove("crate"), SceneEdit::remove("crate")}), InputError);
  EXPECT_FALSE(s.contains("crate"));
  EXPECT_STREQ(toString(SceneEdit::Kind::Move), "move");
}
